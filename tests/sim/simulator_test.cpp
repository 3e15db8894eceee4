#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include <cmath>

#include "design/sim/input_replay.hpp"
#include "design/sim/simulator.hpp"

namespace rotorforge::sim {
namespace {

// Holds hover thrust; counts its calls and the times it saw.
struct HoverController {
  Mixer<double> mixer{paper_vehicle<double>(), INFINITY};
  int calls = 0;
  Command<double> update(const double (&)[12], const Reference<double>&) {
    ++calls;
    Command<double> c{};
    c.u[3] = 9.81;
    double req[4];
    mixer.to_rotor_speeds_squared(c.u, req, c.rotor_speed_squared);
    return c;
  }
};

Scenario hover_scenario(double duration) {
  Scenario s;
  s.name = "hover";
  s.duration = duration;
  s.reference.kind = ReferenceSpec::Kind::kHover;
  return s;
}

TEST(Simulator, CallsTheControllerAtItsOwnSamplePeriod) {
  HoverController c;
  SimulationOptions o;
  o.control_period = 0.005;
  o.trace_period = 0.01;
  const SimulationResult r = simulate(hover_scenario(2.0), paper_vehicle<double>(), c, o);
  EXPECT_EQ(c.calls, 401);  // t = 0, 0.005, ..., 2.0
  EXPECT_EQ(r.trace.rows(), 201u);
  EXPECT_FALSE(r.metrics.divergence.diverged);
  EXPECT_NEAR(r.metrics.final_position_error, 0.0, 1e-9);
  EXPECT_EQ(r.trace.columns()[0], "t");
  EXPECT_EQ(r.trace.columns()[20], "U4");
}

TEST(Simulator, DetectsDivergenceAtTheStepItHappens) {
  // GIVEN no thrust at all: the vehicle falls 50 m in about sqrt(2 * 50 / g) = 3.19 s
  struct Off {
    Command<double> update(const double (&)[12], const Reference<double>&) { return Command<double>{}; }
  } off;
  SimulationOptions o;
  o.divergence_bound = 50.0;
  const SimulationResult r = simulate(hover_scenario(10.0), paper_vehicle<double>(), off, o);
  ASSERT_TRUE(r.metrics.divergence.diverged);
  EXPECT_NEAR(r.metrics.divergence.time, std::sqrt(2 * 50 / 9.81), 0.05);
  EXPECT_LT(r.metrics.divergence.state[kZ], -50.0);
  EXPECT_NE(r.metrics.divergence.reason.find("position error"), std::string::npos);
}

TEST(FlightCheck, NamesEachWayAStateStopsBeingAFlightAndPutsItInWords) {
  const Reference<double> r{};
  model::State x{};
  EXPECT_TRUE(check_flight(x, r, 1.0).flying());
  EXPECT_EQ(divergence_reason(check_flight(x, r, 1.0), 1.0), "");
  x[kX] = 2.0;  // beyond the 1 m bound
  const FlightCheck far = check_flight(x, r, 1.0);
  EXPECT_EQ(far.kind, FlightCheck::Kind::kBeyondBound);
  EXPECT_EQ(far.position_error, 2.0);
  EXPECT_NE(divergence_reason(far, 1.0).find("position error 2 m beyond the bound 1 m"), std::string::npos);
  x[kX] = 0.0;
  x[kTheta] = -(kSingularAttitude + 1e-6);
  EXPECT_EQ(check_flight(x, r, 1.0).kind, FlightCheck::Kind::kSingularAttitude);
  EXPECT_NE(divergence_reason(check_flight(x, r, 1.0), 1.0).find("singular attitude"), std::string::npos);
  x[kDZ] = NAN;  // a non-finite state is named first, with its entry
  const FlightCheck nan = check_flight(x, r, 1.0);
  EXPECT_EQ(nan.kind, FlightCheck::Kind::kNonFinite);
  EXPECT_EQ(nan.entry, kDZ);
  EXPECT_EQ(divergence_reason(nan, 1.0), "non-finite state (entry 11)");
}

TEST(Simulator, IsDeterministicForASeedAndDiffersAcrossSeeds) {
  Scenario s = hover_scenario(3.0);
  s.noise.enabled = true;
  SimulationOptions o;
  HoverController a, b, c;
  const SimulationResult ra = simulate(s, paper_vehicle<double>(), a, o);
  const SimulationResult rb = simulate(s, paper_vehicle<double>(), b, o);
  s.noise.seed = 99;
  const SimulationResult rc = simulate(s, paper_vehicle<double>(), c, o);
  EXPECT_EQ(ra.trace.to_csv(), rb.trace.to_csv());
  EXPECT_NE(ra.trace.to_csv(), rc.trace.to_csv());
}

// GIVEN the same run recorded in memory and streamed to a file WHEN compared THEN the file
// holds exactly the CSV of the in-memory trace, and the streamed trace holds no rows in
// memory (a long run's trace costs disk, not memory).
TEST(Simulator, AStreamedTraceIsTheSameCsvAndHoldsNothingInMemory) {
  Scenario s = hover_scenario(3.0);
  s.noise.enabled = true;
  SimulationOptions o;
  HoverController a, b;
  const SimulationResult held = simulate(s, paper_vehicle<double>(), a, o);
  const std::string path = ::testing::TempDir() + "streamed_trace_" + std::to_string(::getpid()) + ".csv";
  std::remove(path.c_str());
  o.trace_file = path;
  const SimulationResult streamed = simulate(s, paper_vehicle<double>(), b, o);
  EXPECT_TRUE(streamed.trace.streamed() == false);  // closed at the end of the run
  EXPECT_EQ(streamed.trace.rows(), held.trace.rows());
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  EXPECT_EQ(ss.str(), held.trace.to_csv());
  EXPECT_EQ(streamed.trace.to_csv().find('\n') + 1, streamed.trace.to_csv().size()) << "only the header is in memory";
  std::remove(path.c_str());
}

TEST(Simulator, OpenLoopReplayOfHoverStaysPut) {
  InputReplay replay(parse_input_csv("t,U1,U2,U3,U4\n0,0,0,0,9.81\n", "U.csv"), paper_vehicle<double>(), 0.001);
  const SimulationResult r = simulate(hover_scenario(5.0), paper_vehicle<double>(), replay, SimulationOptions{});
  EXPECT_LT(r.metrics.max_position_error, 1e-9);
  EXPECT_EQ(r.metrics.saturation_fraction, 0.0);
}

}  // namespace
}  // namespace rotorforge::sim
