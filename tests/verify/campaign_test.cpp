// Campaigns: the spec's verification block, the draws' values, and a result that depends on
// the draw index and seed alone (threads, blocks and replays give the same numbers).
#include <gtest/gtest.h>

#include <cmath>

#include "design/common/errors.hpp"
#include "design/spec/spec.hpp"
#include "design/verify/campaign.hpp"
#include "design/runs/rotor_observer_design.hpp"
#include "design/verify/campaign_output.hpp"
#include "verify_test_spec.hpp"

namespace rotorforge::verify {
namespace {

using testing::kMixedCampaign;
using testing::short_campaign_spec;

spec::Spec mixed_spec() { return spec::load_spec_text(short_campaign_spec(kMixedCampaign), "mixed.yaml"); }

TEST(VerificationBlock, DefaultsAreTheBuiltInDesignsCampaign) {
  const spec::Spec s = spec::load_spec("");
  const spec::VerificationSettings& v = s.verification;
  EXPECT_EQ(v.scenarios, std::vector<std::string>{"paper-I"});
  const spec::Distribution& mass = v.parameter(spec::VerificationParameter::kMass);
  EXPECT_EQ(mass.kind, spec::Distribution::Kind::kUniform);
  EXPECT_DOUBLE_EQ(mass.min, 0.9);
  EXPECT_DOUBLE_EQ(mass.max, 1.1);
  const spec::Distribution& jz = v.parameter(spec::VerificationParameter::kInertiaZ);
  EXPECT_DOUBLE_EQ(jz.min, 0.75);
  EXPECT_DOUBLE_EQ(jz.max, 1.45);
  // Motor lag up to 20 ms (the plant flies it: campaign_motor_lag_test.cpp).
  const spec::Distribution& lag = v.parameter(spec::VerificationParameter::kMotorTimeConstant);
  EXPECT_EQ(lag.kind, spec::Distribution::Kind::kUniform);
  EXPECT_DOUBLE_EQ(lag.max, 0.02);
  EXPECT_GT(v.sensor_angle, 0.0);
}

TEST(VerificationBlock, DrawsStayWithinTheirDistributions) {
  const spec::Spec s = mixed_spec();
  for (std::uint64_t k = 0; k < 200; ++k) {
    const DrawParameters p = sample_parameters(s.verification, 7, k);
    EXPECT_GE(p.mass_scale, 0.9);
    EXPECT_LT(p.mass_scale, 1.1);
    EXPECT_GE(p.inertia_scale[2], 0.75);
    EXPECT_LE(p.inertia_scale[2], 1.45);
    // Not in the block: the default, uniform [0.75, 1.45].
    EXPECT_GE(p.inertia_scale[0], 0.75);
    EXPECT_LT(p.inertia_scale[0], 1.45);
    for (double e : p.rotor_effectiveness) {
      EXPECT_GE(e, 0.95);
      EXPECT_LT(e, 1.0);
    }
    EXPECT_LE(std::hypot(p.wind[0], p.wind[1]), 3.0);
    EXPECT_DOUBLE_EQ(p.gust_intensity, 0.5);
    EXPECT_GE(p.initial_attitude[2], -0.02);
  }
}

TEST(VerificationBlock, ADrawsValuesDependOnlyOnSeedAndIndex) {
  const spec::Spec s = mixed_spec();
  const auto a = sample_parameters(s.verification, 7, 3).to_array();
  EXPECT_EQ(sample_parameters(s.verification, 7, 3).to_array(), a);
  EXPECT_NE(sample_parameters(s.verification, 8, 3).to_array(), a);
  EXPECT_NE(sample_parameters(s.verification, 7, 4).to_array(), a);
  // Changing one parameter's distribution leaves the others' draws as they were.
  spec::Spec t = spec::load_spec_text(
      short_campaign_spec(std::string(kMixedCampaign) + "    inertia_x: {distribution: uniform, min: 0.5, max: 0.6}\n"),
      "t.yaml");
  const DrawParameters q = sample_parameters(t.verification, 7, 3);
  EXPECT_EQ(q.mass_scale, a[0]);
  EXPECT_NE(q.inertia_scale[0], a[1]);
  EXPECT_EQ(q.drag_scale, a[4]);
}

struct BadBlock {
  const char* name;
  const char* block;
  const char* field;    // expected in the message
  const char* message;  // expected in the message
};
void PrintTo(const BadBlock& b, std::ostream* os) { *os << b.name; }
class BadVerificationBlock : public ::testing::TestWithParam<BadBlock> {};

TEST_P(BadVerificationBlock, IsRefusedNamingTheKey) {
  const BadBlock& b = GetParam();
  try {
    (void)spec::load_spec_text(short_campaign_spec(b.block), "bad.yaml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.yaml:"), std::string::npos) << what;
    EXPECT_NE(what.find(b.field), std::string::npos) << what;
    EXPECT_NE(what.find(b.message), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadVerificationBlock,
    ::testing::Values(
        BadBlock{"UnknownParameter", "  parameters:\n    mas: {distribution: fixed, value: 1}\n", "verification.parameters",
                 "did you mean `mass`"},
        BadBlock{"UnknownDistribution", "  parameters:\n    mass: {distribution: gaussian, mean: 1, stddev: 0.1}\n",
                 "verification.parameters.mass.distribution", "is not one of"},
        BadBlock{"MissingField", "  parameters:\n    mass: {distribution: uniform, min: 0.9}\n",
                 "verification.parameters.mass.max", "needs `max`"},
        BadBlock{"ExtraField", "  parameters:\n    mass: {distribution: uniform, min: 0.9, max: 1.1, mean: 1}\n",
                 "verification.parameters.mass.mean", "has no `mean`"},
        BadBlock{"InvertedBounds", "  parameters:\n    drag: {distribution: uniform, min: 1.5, max: 0.5}\n",
                 "verification.parameters.drag.max", "must be above min"},
        BadBlock{"NegativeScale", "  parameters:\n    mass: {distribution: uniform, min: -0.1, max: 1.1}\n",
                 "verification.parameters.mass", "must stay positive"},
        BadBlock{"EmptyTruncation",
                 "  parameters:\n    inertia_x: {distribution: truncated_normal, mean: 1, stddev: 0.01, min: 1.5, max: 1.6}\n",
                 "verification.parameters.inertia_x", "less than 0.1 %"},
        BadBlock{"UnknownScenario", "  scenarios: [paper-1]\n", "verification.scenarios", "did you mean `paper-I`"},
        BadBlock{"ZeroDraws", "  draws: 0\n", "verification.draws", "outside"}));

TEST(Campaign, ResultsDoNotDependOnThreadsOrBlocks) {
  const spec::Spec s = mixed_spec();
  CampaignSetup setup;
  setup.spec = &s;
  setup.seed = 7;
  const std::vector<DrawResult> one = run_draws(setup, 0, 6, 1);
  const std::vector<DrawResult> two = run_draws(setup, 0, 6, 2);
  // The same draws as two blocks, as two ranks would fly them.
  std::vector<DrawResult> blocks = run_draws(setup, 0, 2, 1);
  for (DrawResult& r : run_draws(setup, 2, 4, 2)) blocks.push_back(std::move(r));
  const std::string csv = draws_csv(one, s.verification);
  EXPECT_EQ(draws_csv(two, s.verification), csv);
  EXPECT_EQ(draws_csv(blocks, s.verification), csv);
  EXPECT_EQ(summary_json(blocks, s.verification, 7, s.file).dump(), summary_json(one, s.verification, 7, s.file).dump());
  // The flat form used to merge ranks keeps every bit.
  std::vector<double> flat(DrawResult::flat_size(2));
  one[3].flatten(flat.data());
  EXPECT_EQ(draws_csv({DrawResult::unflatten(flat.data(), 2)}, s.verification),
            draws_csv({one[3]}, s.verification));
}

TEST(Campaign, DrawsDifferAndReplayAlone) {
  const spec::Spec s = mixed_spec();
  CampaignSetup setup;
  setup.spec = &s;
  setup.seed = 7;
  const std::vector<DrawResult> all = run_draws(setup, 0, 4, 2);
  EXPECT_NE(all[0].scenarios[0].rms_position_error, all[1].scenarios[0].rms_position_error);
  std::vector<sim::SimulationResult> traces;
  const DrawResult again = run_draw(setup, 2, &traces);
  EXPECT_EQ(draws_csv({again}, s.verification), draws_csv({all[2]}, s.verification));
  ASSERT_EQ(traces.size(), 2u);
  EXPECT_GT(traces[0].trace.rows(), 100u);
}

TEST(Campaign, CriteriaDecideThePass) {
  spec::VerificationSettings v;
  v.max_rms_position_error = 0.1;
  v.max_position_error = 0.5;
  v.max_saturation_after_transient = 0.0;
  ScenarioOutcome o;
  o.rms_position_error = 0.05;
  o.max_position_error = 0.2;
  EXPECT_EQ(judge(o, v), 0u);
  o.rms_position_error = 0.2;
  EXPECT_EQ(judge(o, v), static_cast<unsigned>(kFailRms));
  o.max_position_error = NAN;
  EXPECT_EQ(judge(o, v), static_cast<unsigned>(kFailRms | kFailMaxError));
  o.saturation_after_transient = 0.01;
  EXPECT_TRUE(judge(o, v) & kFailSaturation);
  o.diverged = true;
  EXPECT_EQ(judge(o, v), static_cast<unsigned>(kFailDiverged));
  EXPECT_EQ(failure_text(kFailRms | kFailSaturation), "rms|saturation");
}

}  // namespace
}  // namespace rotorforge::verify

namespace rotorforge::verify {
namespace {

TEST(CampaignRotorObserver, TheShippedAllRotorObserverIsWhatTheRotorLossScenariosFly) {
  // GIVEN a campaign of the compensated rotor loss (rotor 1 at 60 % from 5 s), 7 s flights
  std::string yaml = testing::short_campaign_spec(testing::nominal_campaign("", "[helix-rotor1-loss-40-ftc]"));
  yaml = testing::replace_once(yaml, "  duration: 3.0", "  duration: 7.0");
  yaml = testing::replace_once(yaml, "  window: [1.0, 3.0]", "  window: [5.0, 7.0]");
  const spec::Spec s = spec::load_spec_text(yaml, "loss.yaml");
  CampaignSetup setup;
  setup.spec = &s;
  // WHEN a draw flies with no shipped observer (the one designed for the vehicle), with a copy
  // of that design, and with the design's learning rate a hundred times slower
  const DrawResult designed = run_draw(setup, 0);
  runs::RotorObserverGains same = runs::rotor_observer_for(s, s.controller.sample_period).gains;
  setup.rotor_observer = &same;
  const DrawResult copy = run_draw(setup, 0);
  runs::RotorObserverGains slow = same;
  for (double& g : slow.gamma_f) g /= 100.0;
  setup.rotor_observer = &slow;
  const DrawResult slowed = run_draw(setup, 0);
  // THEN the copy flies the same flight to the last bit and the slow observer a worse one:
  // the campaign flies the observer it is given
  ASSERT_EQ(designed.scenarios.size(), 1u);
  EXPECT_EQ(copy.scenarios[0].rms_position_error, designed.scenarios[0].rms_position_error);
  EXPECT_EQ(copy.scenarios[0].max_position_error, designed.scenarios[0].max_position_error);
  EXPECT_GT(slowed.scenarios[0].rms_position_error, 1.2 * designed.scenarios[0].rms_position_error);
}

}  // namespace
}  // namespace rotorforge::verify
