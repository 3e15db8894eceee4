// What the tuner reports: a gains.json the rest of the tool reads back, history.csv, what
// Ipopt added (silently), and progress after every evaluation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "design/cli/common_options.hpp"
#include "design/tuning/ipopt_status.hpp"
#include "design/tuning/progress_line.hpp"
#include "design/tuning/tuner.hpp"
#include "design/tuning/tuning_output.hpp"
#include "tests/tuning/short_spec.hpp"

namespace rotorforge::tuning {
namespace {

using testing::short_spec;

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
