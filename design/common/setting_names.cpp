#include "design/common/setting_names.hpp"

namespace rotorforge {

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

}  // namespace rotorforge
