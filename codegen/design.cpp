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
  c.max_tilt = max_tilt;
  c.min_vertical_acceleration = min_vertical_acceleration;
  return c;
}

}  // namespace rotorforge::codegen
