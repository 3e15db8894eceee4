// The tuner end to end on short scenarios: it lowers the cost, respects bounds and budget,
// repeats bit for bit for a seed whatever the thread count, penalises divergence instead of
// failing, says NoSolution when nothing is stable, names the key of a bad setting, and
// writes a gains.json that the rest of the tool reads back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "design/cli/common_options.hpp"
#include "design/common/errors.hpp"
#include "design/tuning/ipopt_refinement.hpp"
#include "design/tuning/progress_line.hpp"
#include "design/tuning/scenario_set.hpp"
#include "design/tuning/tuner.hpp"
#include "design/tuning/tuning_output.hpp"
#include "tests/tuning/short_spec.hpp"

namespace rotorforge::tuning {
namespace {

using testing::short_spec;

// Gains that no sampled law of Section III survives: slopes and switching gains far beyond
// what a 1 ms sample period can follow (c h >> 2), position gains likewise.
const char* kUnstableBounds =
    "  bounds:\n"
    "    c: [3000, 5000]\n"
    "    k: [500, 1000]\n"
    "    boundary_layer: [0.002, 0.003]\n"
    "    rho: [2000, 3000]\n";

nlohmann::json without(nlohmann::json j, std::initializer_list<const char*> keys) {
  for (const char* k : keys) j.erase(k);
  return j;
}

std::string error_field(const spec::Spec& s) {
  try {
    tune(s);
  } catch (const InputError& e) {
    return e.field();
  } catch (const std::exception& e) {
    return std::string("not an InputError: ") + e.what();
  }
  return "no error";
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
    spec::Spec s = short_spec("  budget: 30\n  monte_carlo: 2\n  seed: 11\n  parameters: [k, rho]\n");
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
  spec::Spec other = short_spec("  budget: 30\n  monte_carlo: 2\n  seed: 12\n  parameters: [k, rho]\n");
  EXPECT_NE(without(gains_json(tune(other), other), {"wall_time_s"}).dump(), runs[0].dump());
}

TEST(Tuner, DivergingGainsArePenalisedNotACrash) {
  const spec::Spec s = short_spec(kUnstableBounds);
  const DecisionSpace space(s.tuning, s.file);
  const std::vector<sim::Scenario> set = tuning_scenarios(s);
  ThreadPool pool(2);
  const CostSettings cs = cost_settings(s.tuning, s.file);
  const Evaluator ev(s, set, space, cs, runs::ControllerKind::kBsmc, pool);
  const PointResult p = ev.evaluate(space.upper());
  EXPECT_FALSE(p.stable);
  for (const ScenarioCost& c : p.scenarios) {
    ASSERT_TRUE(c.diverged) << c.scenario;
    EXPECT_GE(c.cost, cs.divergence_penalty);
    EXPECT_LE(c.cost, 2 * cs.divergence_penalty);
    EXPECT_FALSE(c.divergence_reason.empty());
  }

  // Bounds reaching into the unstable gains: the tuner meets diverging runs on its way and
  // still returns stable gains.
  const spec::Spec wide = short_spec("  budget: 40\n  parameters: [c]\n  bounds: {c: [1.0, 20000.0]}\n");
  const TuningResult r = tune(wide);
  const bool met_divergence = std::any_of(r.history.begin(), r.history.end(), [&](const HistoryRow& h) {
    return h.cost >= wide.tuning.divergence_penalty;
  });
  EXPECT_TRUE(met_divergence);
  EXPECT_TRUE(r.final.stable);
  EXPECT_LT(r.final.cost, wide.tuning.divergence_penalty);
}

TEST(Tuner, AllDivergingBoundsGiveNoSolution) {
  const spec::Spec s = short_spec(std::string("  budget: 12\n") + kUnstableBounds);
  try {
    tune(s);
    FAIL() << "expected NoSolution";
  } catch (const NoSolution& e) {
    EXPECT_EQ(e.stage(), "tuning");
    EXPECT_NE(std::string(e.what()).find("diverge"), std::string::npos) << e.what();
  }
}

TEST(Tuner, AnInvalidSettingIsAnInputErrorNamingTheKey) {
  spec::Spec s = short_spec();
  s.tuning.budget = 0;
  EXPECT_EQ(error_field(s), "tuning.budget");
  s = short_spec();
  s.tuning.global_algorithm = "simplex";
  EXPECT_EQ(error_field(s), "tuning.global_algorithm");
  s = short_spec();
  s.tuning.local_algorithm = "newton";
  EXPECT_EQ(error_field(s), "tuning.local_algorithm");
  s = short_spec();
  s.tuning.parameters = {"k", "k_bs"};  // gains of two different attitude laws
  EXPECT_EQ(error_field(s), "tuning.parameters");
  s = short_spec();
  s.tuning.parameters = {"rho", "command_filter.damping"};
  EXPECT_EQ(error_field(s), "tuning.parameters");
  s = short_spec();
  for (auto& b : s.tuning.bounds)
    if (b.first == "rho") b.second = {3.0, 2.0};
  EXPECT_EQ(error_field(s), "tuning.bounds.rho");
  // What the loader already rejects, with the key and the line.
  auto loader_field = [](const std::string& extra) {
    try {
      short_spec(extra);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("no error");
  };
  EXPECT_EQ(loader_field("  bounds: {c: [5.0, 1.0]}\n"), "tuning.bounds.c");
  EXPECT_EQ(loader_field("  global_algorithm: nelder\n"), "tuning.global_algorithm");
  EXPECT_EQ(loader_field("  budget: 0\n"), "tuning.budget");
}

TEST(Tuner, GainsJsonIsAcceptedByApplyGainsJson) {
  const spec::Spec s = short_spec("  budget: 20\n");
  const TuningResult r = tune(s);
  const nlohmann::json j = gains_json(r, s);
  spec::Spec fresh = short_spec();
  cli::apply_gains_json(fresh, j.dump(2), "gains.json");
  const ControllerGains<double>& g = fresh.controller.gains;
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(g.c[i], r.gains.c[i]);  // bit for bit through the JSON text
    EXPECT_EQ(g.k[i], r.gains.k[i]);
    EXPECT_EQ(g.k_bs[i], r.gains.k_bs[i]);
  }
  for (int i = 0; i < 6; ++i) EXPECT_EQ(g.rho[i], r.gains.rho[i]);
  EXPECT_EQ(g.boundary_layer, r.gains.boundary_layer);
  EXPECT_EQ(g.filter_frequency, r.gains.filter_frequency);
  // What the file says about the run.
  EXPECT_EQ(j["evaluations"], r.evaluations);
  EXPECT_EQ(j["start_cost"]["aggregate"].get<double>(), r.start.cost);
  EXPECT_EQ(j["final_cost"]["scenarios"].size(), r.scenarios.size());
  EXPECT_EQ(j["seed"], s.tuning.seed);
  EXPECT_TRUE(j.contains("wall_time_s"));
  EXPECT_EQ(j["stages"].size(), 2u);
  EXPECT_FALSE(j["stages"][0]["stop_reason"].get<std::string>().empty());
  EXPECT_TRUE(j["ipopt"]["ran"].get<bool>());
  // history.csv: a header and one row per evaluation.
  const std::string csv = history_csv(r);
  EXPECT_EQ(csv.rfind("evaluation,cost,best_cost", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), r.evaluations + 1);
}

TEST(Tuner, IpoptRefinesSilentlyAndIsKeptOnlyWhenFeasibleAndLower) {
  const spec::Spec s = short_spec("  budget: 24\n  ipopt_iterations: 3\n");
  ::testing::internal::CaptureStdout();
  const TuningResult r = tune(s);
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "") << "Ipopt must print nothing";
  const IpoptOutcome& ip = r.ipopt;
  ASSERT_TRUE(ip.ran);
  bool known = false;
  for (int status = -199; status <= 6; ++status) known = known || ip.status == ipopt_status_name(status);
  EXPECT_TRUE(known) << ip.status;
  EXPECT_EQ(ip.status.find("Unknown"), std::string::npos);
  EXPECT_GT(ip.gradient_evaluations, 0);
  EXPECT_LE(ip.iterations, 3);
  if (ip.accepted) {
    EXPECT_TRUE(ip.feasible);
    EXPECT_LT(ip.cost_after, ip.cost_before);
    EXPECT_DOUBLE_EQ(ip.improvement, ip.cost_before - ip.cost_after);
    EXPECT_EQ(r.final.cost, ip.cost_after);
  } else {
    EXPECT_EQ(ip.improvement, 0.0);
    EXPECT_EQ(r.final.cost, ip.cost_before);
  }
  EXPECT_LE(r.final.peak_tilt, ip.accepted ? s.tuning.peak_tilt_limit : INFINITY);

  const spec::Spec off = short_spec("  budget: 5\n  ipopt: false\n");
  const TuningResult r_off = tune(off);
  EXPECT_FALSE(r_off.ipopt.ran);
  EXPECT_EQ(r_off.ipopt.skipped_because, "tuning.ipopt is false");
}

TEST(Tuner, TuningK_bsFliesTheStandardBacksteppingLaw) {
  const spec::Spec s = short_spec("  budget: 10\n  ipopt: false\n  parameters: [c, k_bs]\n");
  const TuningResult r = tune(s);
  EXPECT_EQ(r.controller, runs::ControllerKind::kBackstepping);
  EXPECT_EQ(gains_json(r, s)["controller_law"], "backstepping");
}

TEST(Tuner, ReportsProgressAfterEveryEvaluation) {
  const spec::Spec s = short_spec("  budget: 15\n  ipopt: false\n");
  std::vector<TuningProgress> seen;
  const TuningResult r = tune(s, [&](const TuningProgress& p) { seen.push_back(p); });
  ASSERT_EQ(static_cast<long>(seen.size()), r.evaluations);
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].evaluations, static_cast<long>(i + 1));
    EXPECT_EQ(seen[i].budget, 15);
    EXPECT_GE(seen[i].remaining_s, 0.0);
  }
  EXPECT_EQ(seen.front().stage, "start");
  EXPECT_EQ(seen.back().best_cost, r.history.back().best_cost);

  // Rewritten in place on a terminal; nothing at all otherwise.
  std::ostringstream tty, log;
  ProgressLine interactive(tty, true), quiet(log, false);
  interactive.update(seen.front());
  interactive.finish();
  quiet.update(seen.front());
  quiet.finish();
  EXPECT_EQ(tty.str(), "\r" + ProgressLine::format(seen.front()) + "\n");
  EXPECT_EQ(log.str(), "");
  EXPECT_NE(ProgressLine::format(seen.front()).find("1/15 evaluations"), std::string::npos);
}

}  // namespace
}  // namespace rotorforge::tuning
