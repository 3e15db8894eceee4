// Desired roll, pitch and thrust from the virtual controls v2, v4, v6 of the position loop.
// Eq. (41), corrected per ERRATA item 10, defines them as
//   v2 = (C_phi S_theta C_psi + S_phi S_psi) U4
//   v4 = (C_phi S_theta S_psi - S_phi C_psi) U4
//   v6 = (C_phi C_theta) U4
// and, with psi = psi_r (Remark 3.1), the exact inverse (ERRATA item 11, replacing the
// garbled (42)) is
//   U4 = sqrt(v2^2 + v4^2 + v6^2)
//   phi_d = asin((v2 S_psi - v4 C_psi) / U4)
//   theta_d = atan2(v2 C_psi + v4 S_psi, v6).
// It needs v6 > 0 only. Guards: v6 below min_vertical_acceleration (the vehicle would be
// asked to push down or to fall freely) is raised to it, and |phi_d|, |theta_d| beyond
// max_tilt are clipped; either sets `clamped` (kStatusAttitudeClamped). Under a tilt clip
// U4 keeps the requested magnitude, so the thrust stays bounded by |v|.
#ifndef ROTORFORGE_RUNTIME_DESIRED_ATTITUDE_HPP
#define ROTORFORGE_RUNTIME_DESIRED_ATTITUDE_HPP

#include <cmath>
#include <limits>

namespace rotorforge {

template <class T>
struct DesiredAttitude {
  T roll;    // phi_d [rad]
  T pitch;   // theta_d [rad]
  T yaw;     // psi_d = psi_r [rad]
  T thrust;  // U4 [m/s^2]
  bool clamped;
};

namespace detail {
template <class T>
inline T clip(T value, T limit, bool& clipped) noexcept {
  if (value > limit) { clipped = true; return limit; }
  if (value < -limit) { clipped = true; return -limit; }
  return value;
}
}  // namespace detail

// The forward map (41) (ERRATA item 10): v = [v2, v4, v6] produced by attitude and thrust.
template <class T>
inline void virtual_controls(T roll, T pitch, T yaw, T thrust, T (&v)[3]) noexcept {
  const T cf = std::cos(roll), sf = std::sin(roll), ct = std::cos(pitch), st = std::sin(pitch);
  const T cp = std::cos(yaw), sp = std::sin(yaw);
  v[0] = (cf * st * cp + sf * sp) * thrust;
  v[1] = (cf * st * sp - sf * cp) * thrust;
  v[2] = (cf * ct) * thrust;
}

// The yaw (41) is inverted with, and its cosine and sine. A control step inverts (41) with
// one yaw twice under the feedforward split (controller.hpp, step 3), and controllers that fly
// one reference side by side (a batch of Monte Carlo draws) invert it with the same reference
// yaw: the pair is computed once and passed on (HeadingMemo).
template <class T>
struct Heading {
  T yaw;
  T cos;
  T sin;
};

template <class T>
inline Heading<T> heading(T yaw) noexcept {
  // Side by side so that the compiler can fuse the pair into one sincos call.
  return Heading<T>{yaw, std::cos(yaw), std::sin(yaw)};
}

// The last heading() computed, for controllers that share it (Controller::update); empty
// when made. It answers only for a yaw of the same bits (+0 and -0 have sines of different
// signs).
template <class T>
struct HeadingMemo {
  Heading<T> heading{};
  bool valid = false;

  Heading<T> of(T yaw) noexcept {
    if (valid && heading.yaw == yaw && std::signbit(heading.yaw) == std::signbit(yaw)) return heading;
    heading = rotorforge::heading(yaw);
    valid = true;
    return heading;
  }
};

// The exact inverse of (41), ERRATA item 11, with the guards described above.
template <class T>
inline DesiredAttitude<T> desired_attitude(T v2, T v4, T v6, const Heading<T>& h, T max_tilt,
                                           T min_vertical_acceleration) noexcept {
  DesiredAttitude<T> d{T(0), T(0), h.yaw, T(0), false};
  if (!(v6 >= min_vertical_acceleration)) {
    v6 = min_vertical_acceleration;
    d.clamped = true;
  }
  const T cp = h.cos, sp = h.sin;
  // |v|: directly when the sum of squares is a normal number (every flight), else scaled by
  // the largest entry so that large finite entries do not overflow (nor tiny ones vanish).
  // Plain comparisons, not std::fmax: newlib's fmaxf classifies both arguments first, 60
  // instructions per update on a Cortex-M4F for inputs already known to be finite.
  const T sum = v2 * v2 + v4 * v4 + v6 * v6;
  if (sum >= std::numeric_limits<T>::min() && sum <= std::numeric_limits<T>::max()) {
    d.thrust = std::sqrt(sum);
  } else {
    const T a2 = std::fabs(v2), a4 = std::fabs(v4), a6 = std::fabs(v6);
    const T m = a2 > a4 ? (a2 > a6 ? a2 : a6) : (a4 > a6 ? a4 : a6);
    if (m > T(0)) {
      const T a = v2 / m, b = v4 / m, c = v6 / m;
      d.thrust = m * std::sqrt(a * a + b * b + c * c);
    }
  }
  T sin_roll = d.thrust > T(0) ? (v2 * sp - v4 * cp) / d.thrust : T(0);
  // |sin_roll| <= 1 exactly; rounding may step past it.
  sin_roll = sin_roll > T(1) ? T(1) : (sin_roll < T(-1) ? T(-1) : sin_roll);
  d.roll = detail::clip(std::asin(sin_roll), max_tilt, d.clamped);
  d.pitch = detail::clip(std::atan2(v2 * cp + v4 * sp, v6), max_tilt, d.clamped);
  return d;
}

// The same with the yaw alone.
template <class T>
inline DesiredAttitude<T> desired_attitude(T v2, T v4, T v6, T yaw, T max_tilt,
                                           T min_vertical_acceleration) noexcept {
  return desired_attitude(v2, v4, v6, heading(yaw), max_tilt, min_vertical_acceleration);
}

// Eq. (42) exactly as printed, with a = cos psi_r, b = sin psi_r, c = (v2 + v4)/v6,
// d = a + b. It is not an inverse of (41) (ERRATA item 11) and is kept only so that a test
// can show it; the controller never calls it.
template <class T>
inline DesiredAttitude<T> printed_eq42(T v2, T v4, T v6, T yaw) noexcept {
  const T a = std::cos(yaw), b = std::sin(yaw);
  const T c = (v2 + v4) / v6, d = a + b;
  const T num = a * c * v6 - d * v4;
  DesiredAttitude<T> out{T(0), T(0), yaw, T(0), false};
  out.roll = std::atan(num / (a * v6 * std::sqrt(c * c + d * d)));
  out.pitch = std::atan(c / d);
  out.thrust = (a * a * (c * c + d * d) * v6 * v6 + num * num) / (a * d);
  return out;
}

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_DESIRED_ATTITUDE_HPP
