// The mixer between the inputs U1..U4 and the squared rotor speeds, eq. (10) corrected per
// ERRATA items 6-7 (yaw torque uses tau; lift has no arm length):
//   U1 = l kappa (W4 - W2) / Jx
//   U2 = l kappa (W3 - W1) / Jy
//   U3 = tau (W2 + W4 - W1 - W3) / Jz
//   U4 = kappa (W1 + W2 + W3 + W4) / m            with W_i = Omega_i^2.
// The forward map (to_inputs) is also what the simulated plant uses, with the plant's own
// parameters, so parameter perturbations act physically.
#ifndef ROTORFORGE_RUNTIME_MIXER_HPP
#define ROTORFORGE_RUNTIME_MIXER_HPP

#include <cmath>
#include <limits>

#include "runtime/vehicle.hpp"

namespace rotorforge {

template <class T>
class Mixer {
 public:
  Mixer() noexcept { configure(paper_vehicle<T>(), std::numeric_limits<T>::infinity()); }
  Mixer(const VehicleParams<T>& p, T max_rotor_speed) noexcept { configure(p, max_rotor_speed); }

  // max_rotor_speed [rad/s]; infinity means no upper limit (the paper models none).
  void configure(const VehicleParams<T>& p, T max_rotor_speed) noexcept {
    const T lk = p.arm_length * p.thrust_coefficient;
    // Forward-map gains, precomputed.
    g1_ = lk / p.inertia[0];
    g2_ = lk / p.inertia[1];
    g3_ = p.drag_torque_coefficient / p.inertia[2];
    g4_ = p.thrust_coefficient / p.mass;
    // Inverse of the 4x4 map, written out: with a = U1/g1 = W4 - W2, b = U2/g2 = W3 - W1,
    // c = U3/g3 = W2 + W4 - W1 - W3, d = U4/g4 = W1 + W2 + W3 + W4.
    i1_ = T(1) / g1_;
    i2_ = T(1) / g2_;
    i3_ = T(1) / g3_;
    i4_ = T(1) / g4_;
    max_sq_ = std::isinf(max_rotor_speed) ? std::numeric_limits<T>::infinity()
                                          : max_rotor_speed * max_rotor_speed;
  }

  // U -> W. Writes the requested (unclipped) and the clipped squared speeds; returns true
  // when any requested W_i lies outside [0, Omega_max^2].
  bool to_rotor_speeds_squared(const T (&u)[4], T (&requested)[4], T (&clipped)[4]) const noexcept {
    const T a = u[0] * i1_, b = u[1] * i2_, c = u[2] * i3_, d = u[3] * i4_;
    // Solving the four equations: W1 + W3 = (d - c)/2, W2 + W4 = (d + c)/2,
    // W3 - W1 = b, W4 - W2 = a.
    const T odd = T(0.5) * (d - c), even = T(0.5) * (d + c);
    requested[0] = T(0.5) * (odd - b);
    requested[2] = T(0.5) * (odd + b);
    requested[1] = T(0.5) * (even - a);
    requested[3] = T(0.5) * (even + a);
    bool saturated = false;
    for (int i = 0; i < 4; ++i) {
      T w = requested[i];
      if (!(w >= T(0))) { w = T(0); saturated = true; }
      if (w > max_sq_) { w = max_sq_; saturated = true; }
      clipped[i] = w;
    }
    return saturated;
  }

  // W -> U (eq. 10 corrected).
  void to_inputs(const T (&w)[4], T (&u)[4]) const noexcept {
    u[0] = g1_ * (w[3] - w[1]);
    u[1] = g2_ * (w[2] - w[0]);
    u[2] = g3_ * (w[1] + w[3] - w[0] - w[2]);
    u[3] = g4_ * (w[0] + w[1] + w[2] + w[3]);
  }

  // The gyroscopic rotor speed of ERRATA item 1: varpi = Omega1 - Omega2 + Omega3 - Omega4.
  static T gyro_speed(const T (&w)[4]) noexcept {
    using std::sqrt;
    const T o1 = sqrt(w[0] > T(0) ? w[0] : T(0)), o2 = sqrt(w[1] > T(0) ? w[1] : T(0));
    const T o3 = sqrt(w[2] > T(0) ? w[2] : T(0)), o4 = sqrt(w[3] > T(0) ? w[3] : T(0));
    return o1 - o2 + o3 - o4;
  }

  T max_rotor_speed_squared() const noexcept { return max_sq_; }

 private:
  T g1_{}, g2_{}, g3_{}, g4_{};
  T i1_{}, i2_{}, i3_{}, i4_{};
  T max_sq_{};
};

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_MIXER_HPP
