// Thrust scaling (runtime/position_backstepping.hpp, ControllerConfig::thrust_scaling): the z
// integral's share of v6 read as the thrust effectiveness theta^ = 1 + rho6 lambda_z zeta_z / g
// and applied to the lateral requests v2, v4.
//
// The physics. A plant theta times heavier than the model delivers v / theta on every axis.
// The z integral alone restores the vertical acceleration; on the helix the lateral ones stay
// (1 - 1/theta) of the 1 m/s^2 centripetal acceleration short, which the position-error
// dynamics of closed_loop.hpp's lag estimate turn into centimetres at rho = 2.1 (16 mm for
// theta = 1.1 here). With v2, v4 scaled by theta^ -> theta the deficit vanishes and what is
// left is the command filter's lag, as with the nominal mass (2 mm here).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "tests/runtime/closed_loop.hpp"

namespace rotorforge {
namespace {

using testing::Actuation;
using testing::TrackingResult;
using testing::fly_paper_reference;

// The built-in spec's kind of setting (raw desired angle, tilt from the measured yaw, the
// feedforward split) with integral action on every axis.
ControllerConfig<double> integral_setting() {
  ControllerConfig<double> c = testing::builtin_kind_config();
  for (int i = 0; i < 3; ++i) c.gains.integral[i] = i < 2 ? 1.0 : 10.0;  // the tuned designs' kind: a strong z integral
  c.gains.filter_frequency = 3.0;
  c.gains.feedforward_frequency = 50.0;
  c.integral_limit = 1.0;
  // From hover at the origin onto the helix (1 m away) without asking the rotors for negative
  // thrust on the way.
  c.reference_ramp = 3.0;
  return c;
}

TEST(ThrustScaling, AHeavierPlantIsTrackedAsWellAsTheNominalOne) {
  // GIVEN a plant 10 % heavier than the controller's model, driven by its rotors (no limits:
  // the mass enters where the rotors' thrust becomes acceleration)
  ControllerConfig<double> config = integral_setting();
  config.thrust_scaling = false;
  const TrackingResult additive = fly_paper_reference(config, Actuation::kRotors, 20.0, 5.0, 1.1);
  // WHEN the lateral requests are scaled by the z integral's thrust estimate
  config.thrust_scaling = true;
  const TrackingResult scaled = fly_paper_reference(config, Actuation::kRotors, 20.0, 5.0, 1.1);
  const TrackingResult nominal = fly_paper_reference(config, Actuation::kRotors, 20.0, 5.0, 1.0);
  std::cout << "[ measured ] rms position error, mass +10 %: z integral alone " << additive.rms_position_error
            << " m, with thrust scaling " << scaled.rms_position_error << " m; nominal mass "
            << nominal.rms_position_error << " m\n";
  // THEN the error is that of the nominal plant (within 30 %), several times below the
  // additive integral's
  ASSERT_TRUE(scaled.finite && additive.finite && nominal.finite);
  EXPECT_LT(scaled.rms_position_error, 1.3 * nominal.rms_position_error);
  EXPECT_GT(additive.rms_position_error, 3.0 * scaled.rms_position_error);
}

TEST(ThrustScaling, TheEstimateSettlesAtTheMassRatio) {
  // GIVEN the heavier plant hovering then climbing at 0.5 m/s
  ControllerConfig<double> config = integral_setting();
  config.thrust_scaling = true;
  for (double theta : {1.0, 1.1, 0.9}) {
    Controller<double> controller(config);
    VehicleParams<double> v = paper_vehicle<double>();
    v.mass *= theta;
    const testing::TestPlant plant(v);
    double x[12] = {};
    const double h = config.sample_period;
    // WHEN it flies 30 s of a vertical climb (no lateral motion)
    for (int k = 0; k < 30000; ++k) {
      Reference<double> r{};
      r.position[2] = 0.5 * k * h;
      r.velocity[2] = 0.5;
      const Command<double> cmd = controller.update(x, r);
      double w[4];
      for (int i = 0; i < 4; ++i) w[i] = cmd.rotor_speed_squared[i];
      plant.step_rotors(x, w, h);
    }
    // THEN theta^ is the mass ratio to the drag term a11 z12 / g of the header comment
    // (d_z / m * 0.5 / g, below 1e-3 here)
    EXPECT_NEAR(controller.position_loop().thrust_scale(), theta, 2e-3) << "mass ratio " << theta;
  }
}

TEST(ThrustScaling, WithoutZIntegralActionTheCommandsAreUnchangedBitForBit) {
  // GIVEN integral action on x and y only
  ControllerConfig<double> config = integral_setting();
  config.gains.integral[2] = 0.0;
  config.thrust_scaling = false;
  ControllerConfig<double> scaled_config = config;
  scaled_config.thrust_scaling = true;
  Controller<double> plain(config), scaled(scaled_config);
  const testing::TestPlant plant;
  double x[12] = {0.02, 0.0, -0.03, 0.0, 0.1, 0.0, 0.3, 0.0, -0.2, 0.0, 0.1, 0.0};
  // WHEN both fly the same states along the helix
  for (int k = 0; k < 5000; ++k) {
    const Reference<double> r = testing::paper_reference(k * config.sample_period);
    const Command<double> a = plain.update(x, r), b = scaled.update(x, r);
    // THEN every command is the same, bit for bit (theta^ = 1 exactly)
    for (int i = 0; i < 4; ++i) ASSERT_EQ(a.u[i], b.u[i]) << "sample " << k << ", U" << i + 1;
    ASSERT_EQ(a.status, b.status);
    double u[4];
    for (int i = 0; i < 4; ++i) u[i] = a.u[i];
    plant.step_inputs(x, u, plain.diagnostics().gyro_speed, config.sample_period);
  }
  EXPECT_EQ(scaled.position_loop().thrust_scale(), 1.0);
}

}  // namespace
}  // namespace rotorforge
