#include "design/sim/reference.hpp"

#include <cmath>

namespace rotorforge::sim {

const char* to_string(ReferenceSpec::Kind k) noexcept {
  switch (k) {
    case ReferenceSpec::Kind::kPaperHelix: return "paper_helix";
    case ReferenceSpec::Kind::kHover: return "hover";
    case ReferenceSpec::Kind::kClimb: return "climb";
    case ReferenceSpec::Kind::kCircle: return "circle";
    case ReferenceSpec::Kind::kFigure8: return "figure8";
    case ReferenceSpec::Kind::kWaypoints: return "waypoints";
    case ReferenceSpec::Kind::kSamples: return "samples";
  }
  return "?";
}

bool parse_reference_kind(const std::string& name, ReferenceSpec::Kind& out) noexcept {
  if (name == "paper_helix") { out = ReferenceSpec::Kind::kPaperHelix; return true; }
  if (name == "hover") { out = ReferenceSpec::Kind::kHover; return true; }
  if (name == "climb") { out = ReferenceSpec::Kind::kClimb; return true; }
  if (name == "circle") { out = ReferenceSpec::Kind::kCircle; return true; }
  if (name == "figure8") { out = ReferenceSpec::Kind::kFigure8; return true; }
  if (name == "waypoints") { out = ReferenceSpec::Kind::kWaypoints; return true; }
  if (name == "samples") { out = ReferenceSpec::Kind::kSamples; return true; }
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

constexpr double kPi = 3.14159265358979323846;

// x = cx + r cos(w t), y = cy + r sin(w t): starts at (cx + r, cy) moving along +y.
void circle(const ReferenceSpec& s, double t, Reference<double>& r) {
  const double w = 2 * kPi / s.period, c = std::cos(w * t), n = std::sin(w * t), R = s.radius;
  r.position[0] = s.point[0] + R * c;  r.velocity[0] = -R * w * n;  r.acceleration[0] = -R * w * w * c;
  r.position[1] = s.point[1] + R * n;  r.velocity[1] = R * w * c;   r.acceleration[1] = -R * w * w * n;
  r.position[2] = s.height;
}

// Lemniscate of Gerono: x = cx + r sin(w t), y = cy + (r / 2) sin(2 w t); through the
// centre at t = 0, one figure eight per period.
void figure8(const ReferenceSpec& s, double t, Reference<double>& r) {
  const double w = 2 * kPi / s.period, R = s.radius;
  r.position[0] = s.point[0] + R * std::sin(w * t);
  r.velocity[0] = R * w * std::cos(w * t);
  r.acceleration[0] = -R * w * w * std::sin(w * t);
  r.position[1] = s.point[1] + 0.5 * R * std::sin(2 * w * t);
  r.velocity[1] = R * w * std::cos(2 * w * t);
  r.acceleration[1] = -2 * R * w * w * std::sin(2 * w * t);
  r.position[2] = s.height;
}

}  // namespace

bool same_reference(const ReferenceSpec& a, const ReferenceSpec& b) noexcept {
  return a.kind == b.kind && a.point[0] == b.point[0] && a.point[1] == b.point[1] && a.point[2] == b.point[2] &&
         a.yaw == b.yaw && a.climb_rate == b.climb_rate && a.radius == b.radius && a.period == b.period &&
         a.height == b.height && a.trajectory == b.trajectory;
}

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
    case ReferenceSpec::Kind::kCircle:
      circle(spec, t, r);
      r.yaw = spec.yaw;
      break;
    case ReferenceSpec::Kind::kFigure8:
      figure8(spec, t, r);
      r.yaw = spec.yaw;
      break;
    case ReferenceSpec::Kind::kWaypoints:
    case ReferenceSpec::Kind::kSamples:
      // A data reference without its data (never built by the loader) holds `point`.
      if (spec.trajectory) return spec.trajectory->at(t);
      for (int i = 0; i < 3; ++i) r.position[i] = spec.point[i];
      r.yaw = spec.yaw;
      break;
  }
  return r;
}

}  // namespace rotorforge::sim
