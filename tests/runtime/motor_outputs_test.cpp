// Motor outputs of a command (runtime/motor_outputs.hpp): rotor speeds, thrusts and the
// normalised command through the thrust curve, which must invert the curve exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "runtime/controller.hpp"
#include "runtime/motor_outputs.hpp"
#include "tests/runtime/closed_loop.hpp"

namespace rotorforge {
namespace {

MotorModel<double> model_with(double a, double max_speed) {
  VehicleParams<double> p = paper_vehicle<double>();
  p.thrust_curve = a;
  MotorModel<double> m;
  m.configure(p, max_speed);
  return m;
}

TEST(MotorOutputs, CommandInvertsTheThrustCurve) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> frac(0.0, 1.0);
  for (double a : {0.0, 1e-9, 0.3, 0.7, 1.0}) {
    const MotorModel<double> m = model_with(a, 1924.0);
    for (int n = 0; n < 500; ++n) {
      // GIVEN a squared rotor speed within the limits
      const double w = frac(rng) * 1924.0 * 1924.0;
      const double ws[4] = {w, w, w, w};
      // WHEN turned into a normalised command
      const MotorOutputs<double> o = m.outputs(ws);
      // THEN the thrust curve at that command gives the rotor's thrust back
      ASSERT_GE(o.command[0], 0.0);
      ASSERT_LE(o.command[0], 1.0);
      EXPECT_NEAR(m.thrust_of_command(0, o.command[0]), o.thrust[0], 1e-12 * m.max_thrust(0)) << "a = " << a;
      EXPECT_DOUBLE_EQ(o.thrust[0], 2.98e-6 * w);
      EXPECT_DOUBLE_EQ(o.rotor_speed[0], std::sqrt(w));
    }
  }
}

TEST(MotorOutputs, EndsOfTheRangeAndNoLimit) {
  const MotorModel<double> m = model_with(0.4, 1000.0);
  const double w[4] = {0.0, 1000.0 * 1000.0, 4e6, -5.0};
  const MotorOutputs<double> o = m.outputs(w);
  EXPECT_EQ(o.command[0], 0.0);
  EXPECT_DOUBLE_EQ(o.command[1], 1.0);  // full speed is full command
  EXPECT_EQ(o.command[2], 1.0);         // beyond the limit: clamped
  EXPECT_EQ(o.command[3], 0.0);         // a negative Omega^2 (ideal actuators) turns nothing
  EXPECT_EQ(o.rotor_speed[3], 0.0);
  EXPECT_EQ(o.thrust[3], 0.0);
  // The curve lies below the straight line (T(c) <= T_max c): half the full-scale thrust needs
  // more than half the command.
  const double half[4] = {5e5, 5e5, 5e5, 5e5};
  EXPECT_GT(m.outputs(half).command[0], 0.5);
  // No rotor speed limit: no full-scale thrust, command 0.
  const MotorModel<double> unlimited = model_with(0.4, std::numeric_limits<double>::infinity());
  EXPECT_EQ(unlimited.outputs(half).command[0], 0.0);
  EXPECT_DOUBLE_EQ(unlimited.outputs(half).thrust[0], 2.98e-6 * 5e5);
}

TEST(MotorOutputs, ControllerGivesThemForItsCommand) {
  ControllerConfig<double> c = testing::paper_config<double>();
  c.max_rotor_speed = 1924.0;
  c.vehicle.thrust_curve = 0.5;
  Controller<double> ctrl(c);
  const double x[12] = {};
  const Command<double> cmd = ctrl.update(x, Reference<double>{});
  const MotorOutputs<double> o = ctrl.motor_outputs(cmd);
  double total = 0;
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(o.rotor_speed[i] * o.rotor_speed[i], cmd.rotor_speed_squared[i]);
    total += o.thrust[i];
  }
  EXPECT_NEAR(total, c.vehicle.mass * cmd.u[3], 1e-9);  // the thrusts add up to m U4
}

}  // namespace
}  // namespace rotorforge
