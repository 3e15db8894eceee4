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

const char* law_name(AttitudeLaw law) noexcept {
  return law == AttitudeLaw::kBackstepping ? "backstepping" : "sliding_mode";
}

const char* switching_name(Switching s) noexcept {
  switch (s) {
    case Switching::kSign: return "sign";
    case Switching::kSaturation: return "saturation";
    case Switching::kTanh: return "tanh";
  }
  return "?";
}

bool parse_law(const std::string& name, AttitudeLaw& out) noexcept {
  if (name == "sliding_mode") { out = AttitudeLaw::kSlidingMode; return true; }
  if (name == "backstepping") { out = AttitudeLaw::kBackstepping; return true; }
  return false;
}

bool parse_switching(const std::string& name, Switching& out) noexcept {
  if (name == "sign") { out = Switching::kSign; return true; }
  if (name == "saturation") { out = Switching::kSaturation; return true; }
  if (name == "tanh") { out = Switching::kTanh; return true; }
  return false;
}

}  // namespace rotorforge::codegen
