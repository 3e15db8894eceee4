// The controller's guards: non-finite and huge inputs, status bits, the thrust-fault
// estimate, the gyroscopic speed, reset().
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "tests/runtime/closed_loop.hpp"

namespace rotorforge {
namespace {

using testing::paper_config;
using testing::paper_reference;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool all_finite(const Command<double>& c) {
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(c.u[i]) || !std::isfinite(c.rotor_speed_squared[i])) return false;
  }
  return true;
}

void expect_safe_values(const Command<double>& c, double g) {
  EXPECT_EQ(c.u[0], 0.0);
  EXPECT_EQ(c.u[1], 0.0);
  EXPECT_EQ(c.u[2], 0.0);
  EXPECT_EQ(c.u[3], g);
  // Equal rotor speeds at hover thrust: m g / (4 kappa) each.
  const VehicleParams<double> p = paper_vehicle<double>();
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(c.rotor_speed_squared[i], p.mass * g / (4.0 * p.thrust_coefficient), 1e-6);
  }
}

void expect_safe_command(const Command<double>& c, double g) {
  EXPECT_TRUE(c.status & kStatusNonFiniteInput);
  expect_safe_values(c, g);
}

double hover_state[12] = {};

TEST(ControllerSafety, NonFiniteStateOrReferenceGivesTheSafeCommand) {
  const ControllerConfig<double> config = paper_config<double>();
  Controller<double> c(config);
  const double g = config.vehicle.gravity;
  // GIVEN a NaN in the state
  double x[12] = {};
  x[kDTheta] = kNaN;
  expect_safe_command(c.update(x, paper_reference(0.0)), g);
  // GIVEN an infinite reference entry
  Reference<double> r = paper_reference(1.0);
  r.yaw = kInf;
  expect_safe_command(c.update(hover_state, r), g);
  r = paper_reference(1.0);
  r.acceleration[2] = -kInf;
  expect_safe_command(c.update(hover_state, r), g);
  // GIVEN a non-finite thrust-fault estimate
  c.set_thrust_fault_estimate(kNaN);
  expect_safe_command(c.update(hover_state, paper_reference(0.0)), g);
  // WHEN the estimate is finite again THEN normal flight resumes
  c.set_thrust_fault_estimate(0.0);
  const Command<double> ok = c.update(hover_state, paper_reference(0.0));
  EXPECT_FALSE(ok.status & kStatusNonFiniteInput);
}

TEST(ControllerSafety, FiltersRestartAtTheDesiredAngleAfterNonFiniteInput) {
  // GIVEN a controller that has been flying
  Controller<double> c(paper_config<double>());
  for (int k = 0; k < 500; ++k) c.update(hover_state, paper_reference(k * 1e-3));
  // WHEN one non-finite sample arrives and then a finite one
  double bad[12] = {};
  bad[kX] = kNaN;
  c.update(bad, paper_reference(0.5));
  c.update(hover_state, paper_reference(0.501));
  // THEN the filtered desired angles start exactly at the new desired angles, at rest
  const ControllerDiagnostics<double>& d = c.diagnostics();
  EXPECT_EQ(d.target.angle[0], d.desired.roll);
  EXPECT_EQ(d.target.angle[1], d.desired.pitch);
  EXPECT_EQ(d.target.rate[0], 0.0);
  EXPECT_EQ(d.target.rate[1], 0.0);
}

TEST(ControllerSafety, HugeFiniteInputsNeverProduceNonFiniteCommands) {
  // GIVEN states and references with entries up to 1e300 (products overflow)
  Controller<double> c(paper_config<double>());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(0, 300);
  int fell_back = 0;
  for (int i = 0; i < 3000; ++i) {
    double x[12];
    for (double& xi : x) xi = mantissa(rng) * std::pow(10.0, exponent(rng));
    Reference<double> r = paper_reference(0.0);
    r.position[i % 3] = mantissa(rng) * std::pow(10.0, exponent(rng));
    r.velocity[(i + 1) % 3] = mantissa(rng) * std::pow(10.0, exponent(rng));
    // WHEN the controller is updated
    const Command<double> cmd = c.update(x, r);
    // THEN the command is finite; when something overflowed it is the safe command
    ASSERT_TRUE(all_finite(cmd)) << i;
    EXPECT_FALSE(cmd.status & kStatusNonFiniteInput) << i;  // every input was finite
    if (cmd.status & kStatusCommandRejected) {
      ++fell_back;
      EXPECT_EQ(cmd.u[3], paper_config<double>().vehicle.gravity);
    }
  }
  EXPECT_GT(fell_back, 0);  // the draws do reach the overflow path
}

// An absurd finite command never goes out with status 0: with ideal actuators (no rotor limit
// to saturate against) a huge climb-rate error asks for U4 of order 1e255; the controller
// returns the safe command with kStatusCommandRejected instead, and flies on afterwards.
TEST(ControllerSafety, AnAbsurdFiniteCommandIsRejectedNotSentWithStatusZero) {
  ControllerConfig<double> config = paper_config<double>();
  config.max_rotor_speed = kInf;
  const double g = config.vehicle.gravity;
  for (const double speed : {-1e8, -1e120, -7.7e255}) {
    Controller<double> c(config);
    double x[12] = {};
    x[kDZ] = speed;
    const Command<double> cmd = c.update(x, paper_reference(0.0));
    EXPECT_NE(cmd.status, 0u) << speed;
    EXPECT_TRUE(cmd.status & kStatusCommandRejected) << speed;
    EXPECT_FALSE(cmd.status & kStatusNonFiniteInput) << speed;
    expect_safe_values(cmd, g);
    for (double u : cmd.u) EXPECT_LE(std::fabs(u), Controller<double>::kMaxPlausibleInput);
    const Command<double> next = c.update(hover_state, paper_reference(0.0));
    EXPECT_FALSE(next.status & kStatusCommandRejected) << speed;
  }
}

// In fail-safe the status still tells the truth: a singular attitude keeps its bit, and
// kStatusNonFiniteInput is set only when an input was not finite.
TEST(ControllerSafety, FailSafeStatusKeepsTheSingularAttitudeBit) {
  ControllerConfig<double> config = paper_config<double>();
  config.max_rotor_speed = kInf;
  Controller<double> c(config);
  double x[12] = {};
  x[kPhi] = 1.55;
  x[kDPhi] = kNaN;
  const Command<double> bad_input = c.update(x, paper_reference(0.0));
  EXPECT_TRUE(bad_input.status & kStatusNonFiniteInput);
  EXPECT_TRUE(bad_input.status & kStatusSingularAttitude);
  x[kDPhi] = 0.0;
  x[kDZ] = -1e200;
  const Command<double> rejected = c.update(x, paper_reference(0.0));
  EXPECT_TRUE(rejected.status & kStatusCommandRejected);
  EXPECT_TRUE(rejected.status & kStatusSingularAttitude);
  EXPECT_FALSE(rejected.status & kStatusNonFiniteInput);
}

TEST(ControllerSafety, SingularAttitudeIsFlagged) {
  Controller<double> c(paper_config<double>());
  double x[12] = {};
  // GIVEN roll within 0.1 rad of pi/2 THEN the bit is set
  x[kPhi] = 1.5;
  EXPECT_TRUE(c.update(x, paper_reference(0.0)).status & kStatusSingularAttitude);
  // GIVEN pitch beyond -pi/2 THEN the bit is set
  x[kPhi] = 0.0;
  x[kTheta] = -2.0;
  EXPECT_TRUE(c.update(x, paper_reference(0.0)).status & kStatusSingularAttitude);
  // GIVEN a moderate attitude THEN it is not
  c.reset();
  x[kTheta] = 0.3;
  EXPECT_FALSE(c.update(x, paper_reference(0.0)).status & kStatusSingularAttitude);
}

TEST(ControllerSafety, RotorLimitSaturatesAndIsReported) {
  // GIVEN a rotor limit of 1000 rad/s, below the 1283 rad/s hover speed
  ControllerConfig<double> config = paper_config<double>();
  config.max_rotor_speed = 1000.0;
  Controller<double> c(config);
  Reference<double> r{};
  // WHEN asked to hover THEN the command is clipped, flagged, and the request recorded
  const Command<double> cmd = c.update(hover_state, r);
  EXPECT_TRUE(cmd.status & kStatusRotorSaturated);
  EXPECT_TRUE(c.diagnostics().rotor_saturated);
  for (int i = 0; i < 4; ++i) {
    EXPECT_LE(cmd.rotor_speed_squared[i], 1000.0 * 1000.0);
    EXPECT_GT(c.diagnostics().requested_rotor_speed_squared[i], 1000.0 * 1000.0);
  }
  // GIVEN no limit THEN hover is not saturated and the rotors deliver exactly u
  Controller<double> free(paper_config<double>());
  const Command<double> hover = free.update(hover_state, r);
  EXPECT_FALSE(hover.status & kStatusRotorSaturated);
  double delivered[4];
  free.mixer().to_inputs(hover.rotor_speed_squared, delivered);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(delivered[i], hover.u[i], 1e-12);
  EXPECT_NEAR(hover.u[3], 9.81, 1e-12);
}

TEST(ControllerSafety, DownwardDemandSetsAttitudeClamped) {
  // GIVEN a reference 100 m below (v6 far negative)
  Controller<double> c(paper_config<double>());
  Reference<double> r{};
  r.position[2] = -100.0;
  const Command<double> cmd = c.update(hover_state, r);
  // THEN the thrust is the minimum vertical acceleration, flagged
  EXPECT_TRUE(cmd.status & kStatusAttitudeClamped);
  EXPECT_NEAR(cmd.u[3], 0.981, 1e-12);
  // and a hover reference at the current position is not clamped
  c.reset();
  Reference<double> level{};
  EXPECT_FALSE(c.update(hover_state, level).status & kStatusAttitudeClamped);
}

TEST(ControllerSafety, ThrustFaultEstimateIsSubtractedFromU4) {
  // GIVEN two identical controllers, one told of a 1.5 m/s^2 thrust fault
  Controller<double> a(paper_config<double>()), b(paper_config<double>());
  b.set_thrust_fault_estimate(1.5);
  // WHEN both see the same state THEN U4 differs by exactly the estimate, U1..U3 not at all
  const Command<double> ca = a.update(hover_state, paper_reference(0.0));
  const Command<double> cb = b.update(hover_state, paper_reference(0.0));
  EXPECT_DOUBLE_EQ(ca.u[3] - cb.u[3], 1.5);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(ca.u[i], cb.u[i]);
}

TEST(ControllerSafety, GyroSpeedComesFromThePreviousClippedCommand) {
  Controller<double> c(paper_config<double>());
  // GIVEN a fresh controller THEN varpi = 0
  Command<double> prev = c.update(hover_state, paper_reference(0.0));
  EXPECT_EQ(c.diagnostics().gyro_speed, 0.0);
  // WHEN it keeps flying THEN each step uses varpi of the command before
  double x[12] = {};
  x[kDPsi] = 0.3;
  x[kPhi] = 0.05;
  for (int k = 1; k < 50; ++k) {
    const Command<double> cmd = c.update(x, paper_reference(k * 1e-3));
    EXPECT_EQ(c.diagnostics().gyro_speed, c.mixer().gyro_speed(prev.rotor_speed_squared));
    prev = cmd;
  }
  EXPECT_NE(c.diagnostics().gyro_speed, 0.0);
}

TEST(ControllerSafety, ResetReproducesTheSameCommandsBitForBit) {
  // GIVEN a controller flown on a closed loop, then reset and flown again
  Controller<double> c(paper_config<double>());
  c.set_thrust_fault_estimate(0.2);
  const testing::TestPlant plant;
  Command<double> first[300];
  for (int pass = 0; pass < 2; ++pass) {
    double x[12] = {};
    c.reset();
    c.set_thrust_fault_estimate(0.2);
    for (int k = 0; k < 300; ++k) {
      const Command<double> cmd = c.update(x, paper_reference(k * 1e-3));
      // THEN the second pass repeats the first exactly: all state is in reset()
      if (pass == 0) {
        first[k] = cmd;
      } else {
        for (int i = 0; i < 4; ++i) ASSERT_EQ(cmd.u[i], first[k].u[i]) << k;
        ASSERT_EQ(cmd.status, first[k].status);
      }
      plant.step_rotors(x, cmd.rotor_speed_squared, 1e-3);
    }
  }
}

TEST(ControllerSafety, SlidingSurfaceAccessorsAgreeWithTheDiagnostics) {
  Controller<double> c(paper_config<double>());
  double x[12] = {};
  x[kPhi] = 0.1;
  x[kDTheta] = -0.2;
  c.update(x, paper_reference(0.3));
  const double* s = c.diagnostics().attitude.surface;
  EXPECT_EQ(c.sliding_surface(0), s[0]);
  EXPECT_DOUBLE_EQ(c.attitude_lyapunov(), 0.5 * (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]));
  EXPECT_GT(c.attitude_lyapunov(), 0.0);
}

}  // namespace
}  // namespace rotorforge
