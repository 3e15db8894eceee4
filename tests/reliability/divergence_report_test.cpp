// Numerical health: a simulation that leaves the flight envelope is a success of the tool
// (exit 0, ARCHITECTURE.md) whose metrics.json says so: `diverged: true` and a `divergence`
// block with the time, the reason and the state at that step (design/sim/simulator.hpp).
// Three ways out, each with a time that physics predicts: free fall beyond the position
// bound, a roll torque that flips the vehicle to the singular pi/2, and an input so large
// that the state overflows. A run that ends before the metrics window must not read as
// perfect tracking.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_runner.hpp"

namespace rotorforge::testing {
namespace {

namespace fs = std::filesystem;

struct OpenLoopRun {
  CliResult cli;
  nlohmann::json metrics;
  std::string trace;
};

OpenLoopRun open_loop(const TempDir& d, const std::string& csv, const std::string& scenario = "paper-I") {
  const fs::path u = d.write("U.csv", csv);
  // Ideal actuators: the inputs reach the plant as given, so the plant's own divergence is
  // what is reported (clipped rotors could not deliver the extreme inputs below).
  const fs::path spec = d.write("ideal.yaml", "vehicle: {preset: paper, max_rotor_speed: 0}\nplant: {actuators: ideal}\n");
  OpenLoopRun r{run_cli("-q simulate " + spec.string() + " --scenario " + scenario + " --controller openloop --inputs " +
                        u.string() + " -o " + d.str() + "/out"),
        {}, {}};
  if (r.cli.code == 0) {
    r.metrics = nlohmann::json::parse(read_file(d.path() / "out/metrics.json"));
    r.trace = read_file(d.path() / "out/trace.csv");
  }
  return r;
}

// The time of the last row of trace.csv.
double last_trace_time(const std::string& trace) {
  const std::size_t end = trace.find_last_not_of('\n');
  const std::size_t start = trace.rfind('\n', end);
  return std::stod(trace.substr(start + 1));
}

TEST(DivergenceReport, FreeFallDivergesAtThePositionBoundWithExitZero) {
  // GIVEN no thrust at all from hover at the origin (the paper-I reference starts at (1, 0, 0))
  TempDir d;
  const OpenLoopRun r = open_loop(d, "t,U1,U2,U3,U4\n0,0,0,0,0\n");
  // THEN the run is a success that reports the divergence
  ASSERT_EQ(r.cli.code, 0) << r.cli.err;
  ASSERT_TRUE(r.metrics["diverged"].get<bool>());
  const nlohmann::json& dv = r.metrics["divergence"];
  // AND the time is when the fall (with z_r = 0.5 t climbing away) passes the 50 m bound:
  // g t^2 / 2 + t / 2 = 50 at t = 3.14 s, to within the 1 ms step and the small drag
  const double t = dv["time"].get<double>();
  EXPECT_NEAR(t, 3.14, 0.05);
  EXPECT_NE(dv["reason"].get<std::string>().find("position error"), std::string::npos) << dv["reason"];
  // AND the state is the one at that step: 12 numbers, falling at about g t
  ASSERT_EQ(dv["state"].size(), 12u);
  EXPECT_NEAR(dv["state"][11].get<double>(), -9.81 * t, 0.5);
  EXPECT_LT(dv["state"][10].get<double>(), -45.0);
  // AND the trace stops there instead of running on with a meaningless state
  EXPECT_LE(last_trace_time(r.trace), t + 1e-9);
}

TEST(DivergenceReport, ADivergenceBeforeTheWindowDoesNotReportPerfectTracking) {
  // GIVEN the free fall, which leaves the bound at 3.1 s, before the metrics window [5, 20] s
  TempDir d;
  const OpenLoopRun r = open_loop(d, "t,U1,U2,U3,U4\n0,0,0,0,0\n");
  ASSERT_EQ(r.cli.code, 0) << r.cli.err;
  ASSERT_TRUE(r.metrics["diverged"].get<bool>());
  ASSERT_LT(r.metrics["divergence"]["time"].get<double>(), 5.0);
  // THEN the window's errors are absent (null), or describe the run, but are not a perfect 0:
  // a table of RMS errors must not rank a vehicle that fell out of the sky first
  for (const char* key : {"rms_position_error", "max_position_error", "rms_altitude_error"}) {
    const nlohmann::json& v = r.metrics[key];
    EXPECT_FALSE(v.is_number() && v.get<double>() == 0.0) << key << " = 0 for a run that never reached the window";
  }
}

TEST(DivergenceReport, RollTorqueReachesTheSingularAttitude) {
  // GIVEN U1 = 10 rad/s^2 of roll acceleration with hover thrust
  TempDir d;
  const OpenLoopRun r = open_loop(d, "t,U1,U2,U3,U4\n0,10,0,0,9.81\n");
  ASSERT_EQ(r.cli.code, 0) << r.cli.err;
  ASSERT_TRUE(r.metrics["diverged"].get<bool>());
  const nlohmann::json& dv = r.metrics["divergence"];
  // THEN roll reaches pi/2 at t = sqrt(2 (pi/2) / 10) = 0.56 s (rotational drag is tiny)
  EXPECT_NEAR(dv["time"].get<double>(), std::sqrt(M_PI / 10.0), 0.02);
  EXPECT_NE(dv["reason"].get<std::string>().find("pi/2"), std::string::npos) << dv["reason"];
  EXPECT_NEAR(std::fabs(dv["state"][0].get<double>()), M_PI / 2, 0.01);
}

TEST(DivergenceReport, OverflowingStateIsReportedWithNullsNotNaN) {
  // GIVEN an input at the edge of double: the RK4 sum overflows in the first step
  TempDir d;
  const OpenLoopRun r = open_loop(d, "t,U1,U2,U3,U4\n0,0,0,0,1.7e308\n");
  ASSERT_EQ(r.cli.code, 0) << r.cli.err;
  ASSERT_TRUE(r.metrics["diverged"].get<bool>());
  const nlohmann::json& dv = r.metrics["divergence"];
  // THEN the divergence is caught at the first step as a non-finite state (metrics.json has
  // no NaN; a non-finite entry is null) and the file is valid JSON
  EXPECT_NEAR(dv["time"].get<double>(), 0.001, 1e-12);
  EXPECT_NE(dv["reason"].get<std::string>().find("non-finite state"), std::string::npos) << dv["reason"];
  bool some_null = false;
  for (const auto& v : dv["state"]) some_null = some_null || v.is_null();
  EXPECT_TRUE(some_null);
}

TEST(DivergenceReport, AStableRunHasNoDivergenceBlock) {
  // GIVEN the paper's controller on scenario I THEN it does not diverge and says so
  TempDir d;
  const CliResult r = run_cli("-q simulate --scenario paper-I -o " + d.str() + "/out");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto m = nlohmann::json::parse(read_file(d.path() / "out/metrics.json"));
  EXPECT_FALSE(m["diverged"].get<bool>());
  EXPECT_FALSE(m.contains("divergence"));
  EXPECT_TRUE(m["rms_position_error"].is_number());
}

}  // namespace
}  // namespace rotorforge::testing
