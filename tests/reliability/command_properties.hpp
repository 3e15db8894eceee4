// The properties every command of the controller must have, whatever it was given
// (runtime/controller.hpp, runtime/types.hpp, ARCHITECTURE.md "status"):
//   * u and rotor_speed_squared are finite; every Omega_i^2 lies in [0, Omega_max^2];
//   * a non-finite state, reference or fault estimate gives exactly the safe command
//     (zero torque, hover thrust U4 = g through the mixer) with kStatusNonFiniteInput, and
//     kStatusSingularAttitude exactly when a finite |phi| or |theta| is within the margin;
//   * kStatusNonFiniteInput never comes with a finite input; a finite input whose command
//     overflows or leaves Controller::kMaxPlausibleInput gets the safe command with
//     kStatusCommandRejected (and the singular-attitude bit as on the normal path);
//   * on the normal path (no kStatusNonFiniteInput): kStatusSingularAttitude is set exactly
//     when |phi| or |theta| is within the margin of pi/2; kStatusAttitudeClamped is set when
//     v6 of (41) is below the minimum vertical acceleration (so always when v6 <= 0,
//     ERRATA 11); kStatusRotorSaturated is set exactly when a requested Omega_i^2 was outside
//     [0, Omega_max^2].
// The checker counts the rejected commands.
#pragma once

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "runtime/controller.hpp"
#include "tests/reliability/hostile_values.hpp"

namespace rotorforge::testing {

// What one run of the property saw; the test asserts that every case was reached.
struct PropertyCounts {
  long samples = 0;
  long non_finite_input = 0;
  long overflow_fallback = 0;  // finite input, safe command
  long singular = 0;           // normal path with kStatusSingularAttitude
  long exactly_half_pi = 0;    // |phi| or |theta| == pi/2 exactly (in T)
  long v6_not_positive = 0;    // normal path with v6 <= 0
  long saturated = 0;          // normal path with kStatusRotorSaturated
  long subnormal_input = 0;    // a subnormal entry in a finite input
};

template <class T>
bool finite_input(const HostileSample<T>& s) {
  bool ok = std::isfinite(s.fault_estimate);
  for (T v : s.x) ok = ok && std::isfinite(v);
  const Reference<T>& r = s.r;
  for (int j = 0; j < 3; ++j)
    ok = ok && std::isfinite(r.position[j]) && std::isfinite(r.velocity[j]) && std::isfinite(r.acceleration[j]);
  return ok && std::isfinite(r.yaw) && std::isfinite(r.yaw_rate) && std::isfinite(r.yaw_acceleration);
}

template <class T>
bool has_subnormal(const HostileSample<T>& s) {
  for (T v : s.x)
    if (std::fpclassify(v) == FP_SUBNORMAL) return true;
  return std::fpclassify(s.r.position[0]) == FP_SUBNORMAL || std::fpclassify(s.fault_estimate) == FP_SUBNORMAL;
}

template <class T>
bool same_values(const Command<T>& a, const Command<T>& b) {
  for (int i = 0; i < 4; ++i)
    if (!(a.u[i] == b.u[i]) || !(a.rotor_speed_squared[i] == b.rotor_speed_squared[i])) return false;
  return true;
}

template <class T>
bool same_command(const Command<T>& a, const Command<T>& b) {
  return same_values(a, b) && a.status == b.status;
}

template <class T>
std::string describe(const HostileSample<T>& s, const Command<T>& c) {
  std::ostringstream os;
  os.precision(9);
  os << "x = [";
  for (T v : s.x) os << v << " ";
  os << "] r.position = [" << s.r.position[0] << " " << s.r.position[1] << " " << s.r.position[2]
     << "] r.acceleration = [" << s.r.acceleration[0] << " " << s.r.acceleration[1] << " " << s.r.acceleration[2]
     << "] r.yaw = " << s.r.yaw << " f_hat = " << s.fault_estimate << " -> u = [" << c.u[0] << " " << c.u[1]
     << " " << c.u[2] << " " << c.u[3] << "] W = [" << c.rotor_speed_squared[0] << " " << c.rotor_speed_squared[1]
     << " " << c.rotor_speed_squared[2] << " " << c.rotor_speed_squared[3] << "] status = " << c.status;
  return os.str();
}

// Checks one command. `safe` is the expected safe command, `max_sq` = Omega_max^2 (infinity
// when unlimited), `d` the diagnostics of the controller that produced `c` (or of a runtime
// twin fed the same inputs). Returns "" or what is wrong.
template <class T>
std::string check_command(const HostileSample<T>& s, const Command<T>& c, const Command<T>& safe, T max_sq,
                          T min_vertical_acceleration, const ControllerDiagnostics<T>& d, PropertyCounts& n) {
  ++n.samples;
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(c.u[i]) || !std::isfinite(c.rotor_speed_squared[i])) return "non-finite command";
    if (!(c.rotor_speed_squared[i] >= T(0)) || !(c.rotor_speed_squared[i] <= max_sq))
      return "Omega^2 outside [0, Omega_max^2]";
  }
  const T limit = T(1.5707963267948966) - Controller<T>::kSingularAttitudeMargin;
  const bool singular = std::fabs(s.x[kPhi]) > limit || std::fabs(s.x[kTheta]) > limit;  // false for NaN
  const std::uint32_t singular_bit = singular ? static_cast<std::uint32_t>(kStatusSingularAttitude) : 0u;
  const std::uint32_t safe_bits = safe.status & ~static_cast<std::uint32_t>(kStatusNonFiniteInput);
  const bool finite = finite_input(s);
  if (!finite) {
    ++n.non_finite_input;
    if (!same_values(c, safe)) return "non-finite input without the safe command";
    return c.status == (safe_bits | kStatusNonFiniteInput | singular_bit) ? "" : "non-finite input: status bits wrong";
  }
  if (has_subnormal(s)) ++n.subnormal_input;
  if (c.status & kStatusNonFiniteInput) return "kStatusNonFiniteInput for a finite input";
  for (int i = 0; i < 4; ++i)
    if (!(std::fabs(c.u[i]) <= Controller<T>::kMaxPlausibleInput)) return "a command beyond kMaxPlausibleInput";
  if (c.status & kStatusCommandRejected) {
    ++n.overflow_fallback;
    if (!same_values(c, safe)) return "kStatusCommandRejected without the safe command";
    const std::uint32_t rest = c.status & ~static_cast<std::uint32_t>(kStatusYawBounded);
    return rest == (safe_bits | kStatusCommandRejected | singular_bit) ? "" : "rejected command: status bits wrong";
  }
  if (singular != ((c.status & kStatusSingularAttitude) != 0u)) return "kStatusSingularAttitude wrong";
  if (singular) ++n.singular;
  if (std::fabs(s.x[kPhi]) == HostileValues<T>::kHalfPi || std::fabs(s.x[kTheta]) == HostileValues<T>::kHalfPi)
    ++n.exactly_half_pi;
  const T v6 = d.position.virtual_control[2];
  if (!(v6 >= min_vertical_acceleration) && !(c.status & kStatusAttitudeClamped))
    return "v6 below the minimum without kStatusAttitudeClamped";
  if (v6 <= T(0)) ++n.v6_not_positive;
  bool outside = false;
  for (T w : d.requested_rotor_speed_squared) outside = outside || !(w >= T(0)) || w > max_sq;
  if (outside != ((c.status & kStatusRotorSaturated) != 0u)) return "kStatusRotorSaturated wrong";
  if (outside) ++n.saturated;
  return "";
}

}  // namespace rotorforge::testing
