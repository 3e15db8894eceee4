#include "design/sim/reference.hpp"

#include <cmath>

namespace rotorforge::sim {

const char* to_string(ReferenceSpec::Kind k) noexcept {
  switch (k) {
    case ReferenceSpec::Kind::kPaperHelix: return "paper_helix";
    case ReferenceSpec::Kind::kHover: return "hover";
    case ReferenceSpec::Kind::kClimb: return "climb";
  }
  return "?";
}

bool parse_reference_kind(const std::string& name, ReferenceSpec::Kind& out) noexcept {
  if (name == "paper_helix") { out = ReferenceSpec::Kind::kPaperHelix; return true; }
  if (name == "hover") { out = ReferenceSpec::Kind::kHover; return true; }
  if (name == "climb") { out = ReferenceSpec::Kind::kClimb; return true; }
  return false;
}

namespace {

// Altitude profile of the climb: a quintic blend from 0 to h that reaches the climb rate's
// average, so velocity and acceleration are continuous (no step asked of the thrust loop).
void climb_profile(double h, double rate, double t, double& z, double& dz, double& ddz) {
  const double T = (rate > 0 && h > 0) ? 1.875 * h / rate : 0.0;  // peak speed = rate
  if (T <= 0 || t >= T) { z = h; dz = 0; ddz = 0; return; }
  if (t <= 0) { z = 0; dz = 0; ddz = 0; return; }
  const double s = t / T;
  z = h * (10 * s * s * s - 15 * s * s * s * s + 6 * s * s * s * s * s);
  dz = h / T * (30 * s * s - 60 * s * s * s + 30 * s * s * s * s);
  ddz = h / (T * T) * (60 * s - 180 * s * s + 120 * s * s * s);
}

}  // namespace

Reference<double> evaluate(const ReferenceSpec& spec, double t) noexcept {
  Reference<double> r{};
  switch (spec.kind) {
    case ReferenceSpec::Kind::kPaperHelix:
      r.position[0] = std::cos(t);      r.velocity[0] = -std::sin(t); r.acceleration[0] = -std::cos(t);
      r.position[1] = std::sin(t);      r.velocity[1] = std::cos(t);  r.acceleration[1] = -std::sin(t);
      r.position[2] = 0.5 * t;          r.velocity[2] = 0.5;          r.acceleration[2] = 0.0;
      r.yaw = std::sin(0.5 * t);        r.yaw_rate = 0.5 * std::cos(0.5 * t);
      r.yaw_acceleration = -0.25 * std::sin(0.5 * t);
      break;
    case ReferenceSpec::Kind::kHover:
      for (int i = 0; i < 3; ++i) r.position[i] = spec.point[i];
      r.yaw = spec.yaw;
      break;
    case ReferenceSpec::Kind::kClimb:
      r.position[0] = spec.point[0];
      r.position[1] = spec.point[1];
      climb_profile(spec.point[2], spec.climb_rate, t, r.position[2], r.velocity[2], r.acceleration[2]);
      r.yaw = spec.yaw;
      break;
  }
  return r;
}

}  // namespace rotorforge::sim
