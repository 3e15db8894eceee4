#include "codegen/design.hpp"

#include <limits>

namespace rotorforge::codegen {

ControllerConfig<double> Design::controller_config() const noexcept {
  ControllerConfig<double> c{};
  c.vehicle = vehicle;
  c.gains = gains;
  c.switching = switching;
  c.law = law;
  c.control_filter = control_filter;
  c.sample_period = sample_period;
  // The spec's convention: 0 means no rotor-speed limit, which the runtime writes as infinity.
  c.max_rotor_speed = max_rotor_speed > 0 ? max_rotor_speed : std::numeric_limits<double>::infinity();
  c.min_rotor_speed = min_rotor_speed;
  c.max_tilt = max_tilt;
  c.min_vertical_acceleration = min_vertical_acceleration;
  c.desired_angle_raw = desired_angle_raw;
  c.tilt_from_measured_yaw = tilt_from_measured_yaw;
  c.thrust_scaling = thrust_scaling;
  c.acceleration_limit[2] = yaw_governor_acceleration;
  c.yaw_governor_frequency = yaw_governor_frequency;
  c.reference_ramp = reference_ramp;
  c.integral_limit = integral_limit;
  return c;
}

}  // namespace rotorforge::codegen
