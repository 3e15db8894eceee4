// The tuner end to end on short scenarios: it lowers the cost, respects the bounds and the
// budget with every algorithm, repeats bit for bit for a seed whatever the thread count, and
// flies the law whose gains it searches.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "design/tuning/tuner.hpp"
#include "design/tuning/tuning_output.hpp"
#include "tests/tuning/short_spec.hpp"

namespace rotorforge::tuning {
namespace {

using testing::short_spec;

nlohmann::json without(nlohmann::json j, std::initializer_list<const char*> keys) {
  for (const char* k : keys) j.erase(k);
  return j;
}

TEST(Tuner, LowersTheCostFromTheStartByAClearMargin) {
  const spec::Spec s = short_spec("  budget: 80\n");
  const TuningResult r = tune(s);
  ASSERT_TRUE(r.start.cost > 0);
  EXPECT_TRUE(r.final.stable);
  EXPECT_LT(r.final.cost, 0.7 * r.start.cost) << "start " << r.start.cost << ", final " << r.final.cost;
  // The answer is the best stable point evaluated (or Ipopt's, only when lower).
  double best_stable_history = INFINITY;
  for (const HistoryRow& h : r.history) best_stable_history = std::min(best_stable_history, h.cost);
  EXPECT_LE(r.final.cost, best_stable_history);
}

TEST(Tuner, RespectsTheBoundsAndTheBudget) {
  const spec::Spec s = short_spec("  budget: 25\n  parameters: [c, rho]\n  bounds: {c: [1.0, 9.0], rho: [0.3, 6.0]}\n");
  const TuningResult r = tune(s);
  EXPECT_LE(r.evaluations, 25);
  EXPECT_EQ(static_cast<long>(r.history.size()), r.evaluations);
  long staged = 1;  // the start point
  for (const StageReport& st : r.stages) staged += st.evaluations;
  EXPECT_EQ(staged, r.evaluations);
  for (std::size_t i = 1; i < r.history.size(); ++i) EXPECT_LE(r.history[i].best_cost, r.history[i - 1].best_cost);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GE(r.gains.c[i], 1.0);
    EXPECT_LE(r.gains.c[i], 9.0);
  }
  for (int i = 0; i < 6; ++i) {
    EXPECT_GE(r.gains.rho[i], 0.3);
    EXPECT_LE(r.gains.rho[i], 6.0);
  }
  // Gains not searched keep the spec's values exactly.
  for (int i = 0; i < 3; ++i) EXPECT_EQ(r.gains.k[i], s.controller.gains.k[i]);
  EXPECT_EQ(r.gains.boundary_layer, s.controller.gains.boundary_layer);
  EXPECT_EQ(r.gains.filter_frequency, s.controller.gains.filter_frequency);
}

TEST(Tuner, EveryAlgorithmRunsWithinTheBudgetAndNamesItsStopReason) {
  const std::vector<std::pair<std::string, std::string>> plans = {
      {"crs2", "bobyqa"}, {"isres", "sbplx"}, {"mlsl", "bobyqa"}, {"direct", "none"}, {"none", "sbplx"}};
  for (const auto& [global, local] : plans) {
    const spec::Spec s = short_spec("  budget: 30\n  ipopt: false\n  parameters: [rho]\n  global_algorithm: " + global +
                                    "\n  local_algorithm: " + local + "\n");
    const TuningResult r = tune(s);
    EXPECT_LE(r.evaluations, 30) << global << " + " << local;
    EXPECT_EQ(r.stages.size(), std::size_t(global != "none") + std::size_t(local != "none"));
    for (const StageReport& st : r.stages) {
      EXPECT_FALSE(st.stop_reason.empty()) << st.stage;
      const std::set<std::string> names = {"SUCCESS",         "STOPVAL_REACHED", "FTOL_REACHED", "XTOL_REACHED",
                                           "MAXEVAL_REACHED", "MAXTIME_REACHED", "ROUNDOFF_LIMITED"};
      EXPECT_EQ(names.count(st.stop_reason), 1u) << st.stage << ": " << st.stop_reason;
    }
    if (global == "crs2") {
      EXPECT_EQ(r.stages[0].nlopt_name, "GN_CRS2_LM");
    }
    if (global == "mlsl") {
      EXPECT_EQ(r.stages[0].nlopt_name, "G_MLSL_LDS");
    }
    if (global == "direct") {
      EXPECT_EQ(r.stages[0].evaluations, 29) << "no local stage: the global one gets the rest";
    }
    EXPECT_LE(r.final.cost, r.start.cost);
  }
}

TEST(Tuner, TheSameSeedGivesIdenticalGainsJsonWithOneAndWithTwoThreads) {
  std::vector<nlohmann::json> runs;
  for (int threads : {1, 1, 2, 2}) {
    spec::Spec s = short_spec("  budget: 20\n  seed: 11\n  parameters: [k, rho]\n");
    s.tuning.threads = threads;
    const TuningResult r = tune(s);
    EXPECT_EQ(r.threads, threads);
    runs.push_back(without(gains_json(r, s), {"wall_time_s"}));
  }
  EXPECT_EQ(runs[0].dump(), runs[1].dump()) << "1 thread, twice";
  EXPECT_EQ(runs[2].dump(), runs[3].dump()) << "2 threads, twice";
  // And the thread count changes nothing but the field that records it.
  EXPECT_EQ(without(runs[0], {"threads"}).dump(), without(runs[2], {"threads"}).dump());
  // A different seed is a different search (and different Monte Carlo plants).
  spec::Spec other = short_spec("  budget: 20\n  seed: 12\n  parameters: [k, rho]\n");
  EXPECT_NE(without(gains_json(tune(other), other), {"wall_time_s"}).dump(), runs[0].dump());
}

TEST(Tuner, TuningK_bsFliesTheStandardBacksteppingLaw) {
  const spec::Spec s = short_spec("  budget: 10\n  ipopt: false\n  parameters: [c, k_bs]\n");
  const TuningResult r = tune(s);
  EXPECT_EQ(r.controller, runs::ControllerKind::kBackstepping);
  EXPECT_EQ(gains_json(r, s)["controller_law"], "backstepping");
}

}  // namespace
}  // namespace rotorforge::tuning
