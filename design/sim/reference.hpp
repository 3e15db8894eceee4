// Reference trajectories: position, velocity, acceleration, yaw and its derivatives,
// evaluated analytically so the position loop's dv1, dv3, dv5 are exact (eq. 20-40).
#pragma once

#include <string>

#include "runtime/types.hpp"

namespace rotorforge::sim {

struct ReferenceSpec {
  enum class Kind {
    kPaperHelix,  // Section V.A: {cos t, sin t, 0.5 t, sin 0.5 t}
    kHover,       // hold `point` and `yaw`
    kClimb        // vertical take-off: smooth climb to `point`[2] at `climb_rate`, then hover
  };
  Kind kind = Kind::kPaperHelix;
  double point[3] = {0, 0, 0};  // hover / climb target [m]
  double yaw = 0;               // [rad]
  double climb_rate = 0.5;      // [m/s]
};

const char* to_string(ReferenceSpec::Kind k) noexcept;
// Returns false when name is not a known kind.
bool parse_reference_kind(const std::string& name, ReferenceSpec::Kind& out) noexcept;

Reference<double> evaluate(const ReferenceSpec& spec, double t) noexcept;

}  // namespace rotorforge::sim
