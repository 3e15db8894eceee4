// A spec's vehicle: given in full or from a preset, never filled in silently; unit slips
// caught by what they imply; the motor model's keys.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "design/common/errors.hpp"
#include "design/spec/spec.hpp"
#include "design/spec/vehicle_presets.hpp"

namespace rotorforge::spec {
namespace {

InputError vehicle_error(const std::string& yaml) {
  try {
    load_spec_text(yaml, "v.yaml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << yaml;
  return InputError("", 0, "", "");
}

bool says(const InputError& e, const std::string& text) { return std::string(e.what()).find(text) != std::string::npos; }

TEST(VehicleSpec, APartialVehicleNamesEveryMissingKey) {
  // GIVEN a user's vehicle with only its mass and inertia (the rest used to be the paper's)
  const InputError e = vehicle_error("vehicle:\n  mass: 1.5\n  inertia: [0.02, 0.02, 0.04]\n");
  // THEN the first missing key is the error's field, and the message lists them all
  EXPECT_EQ(e.field(), "vehicle.arm_length") << e.what();
  EXPECT_EQ(e.line(), 2) << e.what();
  for (const char* k : {"thrust_coefficient", "rotor_inertia", "rotational_drag", "translational_drag", "max_rotor_speed", "frame"})
    EXPECT_TRUE(says(e, k)) << k << ": " << e.what();
  EXPECT_FALSE(says(e, " inertia,")) << e.what();  // given (rotor_inertia is not)
  EXPECT_TRUE(says(e, "crazyflie-2.1")) << e.what();  // the presets are offered
}

TEST(VehicleSpec, NoVehicleBlockIsAnError) {
  const InputError e = vehicle_error("simulation: {duration: 3}\n");
  EXPECT_EQ(e.field(), "vehicle");
  EXPECT_TRUE(says(e, "missing"));
}

TEST(VehicleSpec, EveryPresetLoadsAsAPlausibleVehicle) {
  for (const VehiclePreset& p : vehicle_presets()) {
    const Spec s = load_spec_text("vehicle: {preset: " + p.name + "}\n", "p.yaml");
    EXPECT_EQ(s.preset, p.name);
    const VehicleParams<double>& v = s.vehicle;
    const double omega = s.controller.max_rotor_speed;
    const double tw = 4 * v.thrust_coefficient * omega * omega / (v.mass * v.gravity);
    EXPECT_GT(tw, 1.5) << p.name;
    EXPECT_LT(tw, 4.0) << p.name;
    EXPECT_EQ(s.motor_lag, v.motor_time_constant > 0) << p.name;
  }
}

TEST(VehicleSpec, KeysBesideAPresetOverrideIt) {
  const Spec s = load_spec_text("vehicle:\n  preset: crazyflie-2.1\n  mass: 0.032\n", "cf.yaml");
  EXPECT_DOUBLE_EQ(s.vehicle.mass, 0.032);
  EXPECT_DOUBLE_EQ(s.vehicle.thrust_coefficient, 2.88e-8);
  EXPECT_DOUBLE_EQ(s.vehicle.inertia[2], 2.9262e-5);
  // X frame: rotor 1 front-right, counter-clockwise
  EXPECT_GT(s.vehicle.rotor_position[0][0], 0.0);
  EXPECT_LT(s.vehicle.rotor_position[0][1], 0.0);
  EXPECT_EQ(s.vehicle.rotor_spin[0], 1.0);
  // The spec's own rotors replace the preset's frame.
  const Spec r = load_spec_text(R"(vehicle:
  preset: generic-450
  rotors:
    - {position: [0.2, 0], spin: ccw}
    - {position: [0, -0.2], spin: cw}
    - {position: [-0.2, 0], spin: ccw}
    - {position: [0, 0.2], spin: cw}
)",
                                "r.yaml");
  EXPECT_DOUBLE_EQ(r.vehicle.rotor_position[1][1], -0.2);
}

TEST(VehicleSpec, MassInGramsIsCaughtByItsThrustToWeight) {
  const InputError e = vehicle_error("vehicle:\n  preset: crazyflie-2.1\n  mass: 27\n");
  EXPECT_EQ(e.field(), "vehicle.mass") << e.what();
  EXPECT_EQ(e.line(), 3);
  EXPECT_TRUE(says(e, "thrust-to-weight")) << e.what();
  EXPECT_TRUE(says(e, "grams")) << e.what();
}

TEST(VehicleSpec, TooLittleThrustIsAnError) {
  // 0.47 of the weight: 2 kg at the paper's thrust, 4.8 kg
  const InputError e = vehicle_error("vehicle:\n  preset: paper\n  mass: 4.8\n");
  EXPECT_EQ(e.field(), "vehicle.mass") << e.what();
  EXPECT_TRUE(says(e, "cannot take off")) << e.what();
}

TEST(VehicleSpec, RpmForRadPerSecondIsCaught) {
  const InputError e = vehicle_error("vehicle:\n  preset: crazyflie-2.1\n  max_rotor_speed: 22000\n");
  EXPECT_EQ(e.field(), "vehicle.max_rotor_speed") << e.what();
  EXPECT_TRUE(says(e, "rpm")) << e.what();
  EXPECT_TRUE(says(e, "2303.8 rad/s")) << e.what();
}

TEST(VehicleSpec, MillimetresForMetresAreCaught) {
  const InputError e = vehicle_error("vehicle:\n  preset: crazyflie-2.1\n  arm_length: 46\n");
  EXPECT_EQ(e.field(), "vehicle.arm_length") << e.what();
  EXPECT_TRUE(says(e, "mm")) << e.what();
}

TEST(VehicleSpec, UnknownPresetSuggestsTheNearest) {
  const InputError e = vehicle_error("vehicle: {preset: crazyflie-21}\n");
  EXPECT_EQ(e.field(), "vehicle.preset");
  EXPECT_TRUE(says(e, "did you mean `crazyflie-2.1`")) << e.what();
}

TEST(VehicleSpec, MotorLagFollowsTheTimeConstantAndTheActuators) {
  EXPECT_TRUE(load_spec_text("vehicle: {preset: asctec-hummingbird}\n", "a.yaml").motor_lag);
  EXPECT_FALSE(load_spec_text("vehicle: {preset: asctec-hummingbird}\nplant: {motor_lag: off}\n", "a.yaml").motor_lag);
  EXPECT_FALSE(load_spec_text("vehicle: {preset: asctec-hummingbird}\nplant: {actuators: ideal}\n", "a.yaml").motor_lag);
  EXPECT_FALSE(load_spec_text("vehicle: {preset: paper}\n", "a.yaml").motor_lag);
  const InputError e = vehicle_error("vehicle: {preset: paper}\nplant: {motor_lag: on}\n");
  EXPECT_EQ(e.field(), "plant.motor_lag");
  EXPECT_TRUE(says(e, "motor_time_constant")) << e.what();
  const Spec s = load_spec_text("vehicle: {preset: generic-450, thrust_curve: 0.4}\n", "t.yaml");
  EXPECT_DOUBLE_EQ(s.vehicle.thrust_curve, 0.4);
  EXPECT_DOUBLE_EQ(s.vehicle.motor_time_constant, 0.05);
}

}  // namespace
}  // namespace rotorforge::spec
