// The cost of a run and of the scenario set, on hand-made metrics (no simulation): the
// terms add up as documented, a diverged run is penalised and graded by how early it
// diverged, the tilt penalty is continuous at its limit, the aggregates combine as named.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "design/common/errors.hpp"
#include "design/tuning/tuning_cost.hpp"
#include "tests/tuning/short_spec.hpp"

namespace rotorforge::tuning {
namespace {

// ise, itae: the position terms; the yaw-target terms are zero unless a test sets them.
sim::Metrics flown(double ise, double itae = 0) {
  sim::Metrics m;
  m.scenario = "s";
  m.position_ise = ise;
  m.position_itae = itae;
  // The reference-yaw figures are not what the cost reads (see YawCountsAgainstTheTarget).
  m.integral_squared_error = 1e3;
  m.itae = 1e3;
  m.total_variation = {10, 20, 30, 40};
  m.saturation_fraction = 0.25;
  m.saturation_fraction_after_transient = 0.125;
  m.window_steps = 10;
  m.max_tilt = 0.3;
  return m;
}

sim::Metrics diverged_at(double t) {
  sim::Metrics m = flown(0.0);
  m.divergence.diverged = true;
  m.divergence.time = t;
  m.divergence.reason = "position error beyond the bound";
  return m;
}

TEST(TuningCost, TermsOfAStableRunAddUp) {
  CostSettings s;
  s.chattering_weight = 1e-3;
  s.saturation_weight = 2.0;
  const ScenarioCost c = scenario_cost(flown(0.5, 7.0), 20.0, s);
  EXPECT_FALSE(c.diverged);
  EXPECT_DOUBLE_EQ(c.tracking, 0.5);
  // TV of U1..U3 per window step relative to the authority (here 1 rad/s^2 and 10 steps);
  // U4 does not count.
  EXPECT_DOUBLE_EQ(c.chattering, 1e-3 * (10 + 20 + 30) / 10.0);
  // The saturation term counts the steps after the transient only.
  EXPECT_DOUBLE_EQ(c.saturation, 2.0 * 0.125);
  EXPECT_EQ(c.tilt, 0.0);
  EXPECT_DOUBLE_EQ(c.cost, 0.5 + 0.006 + 0.25);
  s.tracking = TrackingTerm::kItae;
  EXPECT_DOUBLE_EQ(scenario_cost(flown(0.5, 7.0), 20.0, s).tracking, 7.0);
}

TEST(TuningCost, ARunWithProcessNoisePaysNothingForRotorRequestsBeyondTheLimits) {
  // GIVEN the same metrics, once from a noise-free run and once from a run with scenario
  // III's process noise
  CostSettings s;
  s.chattering_weight = 1e-3;
  s.saturation_weight = 2.0;
  const ScenarioCost quiet = scenario_cost(flown(0.5), 20.0, s, false);
  const ScenarioCost noisy = scenario_cost(flown(0.5), 20.0, s, true);
  // THEN the noisy run's cost has no saturation term and every other term unchanged
  EXPECT_DOUBLE_EQ(quiet.saturation, 0.25);
  EXPECT_EQ(noisy.saturation, 0.0);
  EXPECT_EQ(noisy.tracking, quiet.tracking);
  EXPECT_EQ(noisy.chattering, quiet.chattering);
  EXPECT_DOUBLE_EQ(noisy.cost, quiet.cost - 0.25);
  // AND a diverged noisy run still pays the full divergence penalty
  EXPECT_EQ(scenario_cost(diverged_at(4.0), 20.0, s, true).cost, scenario_cost(diverged_at(4.0), 20.0, s, false).cost);
}

TEST(TuningCost, YawCountsAgainstTheTargetTheLawTracksInMetresOfArc) {
  CostSettings s;
  s.chattering_weight = 0;
  s.saturation_weight = 0;
  s.yaw_length = 0.25;
  sim::Metrics m = flown(0.5, 7.0);
  m.yaw_target_ise = 2.0;
  m.yaw_target_itae = 3.0;
  // A large error against the raw reference (a yaw the governor keeps from the law) costs
  // nothing; the error against the governed target weighs as (l e_psi)^2.
  m.rms_yaw_error = 1.0;
  EXPECT_DOUBLE_EQ(scenario_cost(m, 20.0, s).tracking, 0.5 + 0.0625 * 2.0);
  s.tracking = TrackingTerm::kItae;
  EXPECT_DOUBLE_EQ(scenario_cost(m, 20.0, s).tracking, 7.0 + 0.25 * 3.0);
  s.yaw_length = 0;
  EXPECT_DOUBLE_EQ(scenario_cost(m, 20.0, s).tracking, 7.0);
}

TEST(TuningCost, ADivergedRunCostsMoreThanThePenaltyAndMoreTheEarlierItDiverged) {
  CostSettings s;
  s.divergence_penalty = 1e4;
  const double early = scenario_cost(diverged_at(0.5), 10.0, s).cost;
  const double late = scenario_cost(diverged_at(9.0), 10.0, s).cost;
  EXPECT_GT(early, late);
  EXPECT_GE(late, s.divergence_penalty);
  EXPECT_LE(early, 2 * s.divergence_penalty);
  EXPECT_TRUE(std::isfinite(early));
  const ScenarioCost c = scenario_cost(diverged_at(0.5), 10.0, s);
  EXPECT_TRUE(c.diverged);
  EXPECT_EQ(c.divergence_time, 0.5);
  EXPECT_EQ(c.divergence_reason, "position error beyond the bound");
  // Any diverged run costs more than a bad but bounded one.
  EXPECT_GT(late, scenario_cost(flown(500.0), 10.0, s).cost);
}

TEST(TuningCost, NonFiniteMetricsCountAsDivergedNotAsNaN) {
  CostSettings s;
  const ScenarioCost c = scenario_cost(flown(NAN), 10.0, s);
  EXPECT_TRUE(c.diverged);
  EXPECT_TRUE(std::isfinite(c.cost));
  EXPECT_GE(c.cost, s.divergence_penalty);
}

TEST(TuningCost, TiltPenaltyStartsAtTheLimitAndGrowsContinuously) {
  CostSettings s;
  s.tilt_limit = 0.8;
  auto tilt_cost = [&](double tilt) {
    sim::Metrics m = flown(0.0);
    m.max_tilt = tilt;
    return scenario_cost(m, 10.0, s).tilt;
  };
  EXPECT_EQ(tilt_cost(0.79), 0.0);
  EXPECT_EQ(tilt_cost(0.8), 0.0);
  EXPECT_LT(tilt_cost(0.8001), 1e-3);  // no jump at the limit
  EXPECT_GT(tilt_cost(1.0), tilt_cost(0.9));
  EXPECT_NEAR(tilt_cost(M_PI / 2), s.divergence_penalty, 1e-6);
}

TEST(TuningCost, AggregatesCombineTheRunsAsNamed) {
  std::vector<ScenarioCost> runs(3);
  runs[0].cost = 1;
  runs[1].cost = 5;
  runs[2].cost = 3;
  EXPECT_DOUBLE_EQ(aggregate_cost(runs, Aggregate::kMean), 3.0);
  EXPECT_DOUBLE_EQ(aggregate_cost(runs, Aggregate::kWorst), 5.0);
  EXPECT_DOUBLE_EQ(aggregate_cost(runs, Aggregate::kMeanPlusWorst), 8.0);
}

TEST(TuningCost, SettingsComeFromTheSpecAndBadNamesAreInputErrors) {
  spec::TuningSettings t = testing::short_spec("  cost: itae\n  aggregate: mean+worst\n  chattering_weight: 0.5\n").tuning;
  const CostSettings s = cost_settings(t, "x.yaml");
  EXPECT_EQ(s.tracking, TrackingTerm::kItae);
  EXPECT_EQ(s.aggregate, Aggregate::kMeanPlusWorst);
  EXPECT_EQ(s.chattering_weight, 0.5);
  t.aggregate = "median";
  try {
    cost_settings(t, "x.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "tuning.aggregate");
  }
}

// GIVEN runs with every kind of value a run can carry (NaN, infinities, -0, a long reason
// with bytes beyond ASCII) WHEN they are packed to doubles and read back, one after the other
// THEN every field has its bits again, and a cut packing is refused.
TEST(TuningCost, PackedRunsReadBackBitForBit) {
  auto same_bits = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  ScenarioCost a = scenario_cost(diverged_at(1.25), 3.0, CostSettings{});
  a.scenario = "paper-III";
  a.divergence_reason = "tilt \xc2\xb0 beyond 90, state not finite\n";
  a.tracking = std::nan("");
  a.chattering = -0.0;
  a.max_rotor_speed = INFINITY;
  ScenarioCost b = scenario_cost(flown(0.5, 0.25), 3.0, CostSettings{});
  b.scenario = "";
  b.tilt = 1e-310;  // subnormal
  b.saturation = -INFINITY;
  std::vector<double> packed;
  pack_scenario_cost(a, packed);
  pack_scenario_cost(b, packed);
  std::size_t at = 0;
  for (const ScenarioCost* want : {&a, &b}) {
    const ScenarioCost got = unpack_scenario_cost(packed, at);
    EXPECT_EQ(got.scenario, want->scenario);
    EXPECT_EQ(got.divergence_reason, want->divergence_reason);
    EXPECT_EQ(got.diverged, want->diverged);
    for (auto field : {&ScenarioCost::cost, &ScenarioCost::tracking, &ScenarioCost::chattering,
                       &ScenarioCost::saturation, &ScenarioCost::tilt, &ScenarioCost::divergence_time,
                       &ScenarioCost::max_tilt, &ScenarioCost::max_rotor_speed})
      EXPECT_TRUE(same_bits(got.*field, want->*field)) << got.*field << " vs " << want->*field;
  }
  EXPECT_EQ(at, packed.size());
  packed.pop_back();
  at = 0;
  unpack_scenario_cost(packed, at);
  EXPECT_THROW(unpack_scenario_cost(packed, at), std::runtime_error);
}

}  // namespace
}  // namespace rotorforge::tuning
