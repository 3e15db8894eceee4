// Attitude sliding-mode control, eq. (12)-(19) and its final form (43), with ERRATA items
// 2-3 (signed gyroscopic terms), 8 (the yaw law uses psi_r) and 15 (surfaces on the attitude
// errors). For axis i = 1, 2, 3 (roll, pitch, yaw):
//   eps_i = chi_d - chi                          (desired - measured angle)
//   s_i   = d(eps_i)/dt + c_i eps_i              (12), (17)
//   U_i   = chi_d'' + c_i d(eps_i)/dt - f_i(x) + k_i sw(s_i) + eta_i s_i   (14), (17), (43)
// where f_i is the drift of (9) corrected (ERRATA 3):
//   f_1 = a1 x4 x6 - a2 varpi x4 - a3 x2
//   f_2 = a4 x2 x6 + a5 varpi x2 - a6 x4
//   f_3 = a7 x2 x4 - a8 x6.
// On the model, ds_i/dt = -k_i sw(s_i) - eta_i s_i, so V_s = (s1^2 + s2^2 + s3^2)/2 of (18)
// has dV_s/dt = -sum (k_i s_i sw(s_i) + eta_i s_i^2) <= 0 (19), since s sw(s) >= 0 for every
// switching form. eta_i = 0 is the paper's constant-rate reaching law; eta_i > 0 adds the
// proportional reaching term of the exponential reaching law, so an unmodelled torque
// (rotor drag on yaw, say) is resisted in proportion to s_i and not by k_i alone, and the
// boundary-layer forms keep a stiff surface with a small k_i (little chattering).
//
// The yaw error is taken modulo 2 pi, into [-pi, pi]: the paper leaves angle wrapping open,
// and a wrapped measurement of an unwrapped reference would otherwise ask for whole turns.
#ifndef ROTORFORGE_RUNTIME_ATTITUDE_SMC_HPP
#define ROTORFORGE_RUNTIME_ATTITUDE_SMC_HPP

#include <cmath>

#include "runtime/switching.hpp"
#include "runtime/vehicle.hpp"

namespace rotorforge {

// Desired roll, pitch, yaw with their first and second time derivatives.
template <class T>
struct AttitudeTarget {
  T angle[3];
  T rate[3];
  T acceleration[3];
};

// eps_i, d(eps_i)/dt and s_i for the three axes.
template <class T>
struct AttitudeErrors {
  T error[3];
  T error_rate[3];
  T surface[3];
};

// f_i(x) of (9) corrected (ERRATA item 3), the terms both attitude laws cancel.
template <class T>
inline void attitude_drift(const ModelCoefficients<T>& m, const T (&x)[12], T varpi,
                           T (&f)[3]) noexcept {
  const T p = x[1], q = x[3], r = x[5];  // x2, x4, x6: roll, pitch, yaw rates
  f[0] = m.a[1] * q * r - m.a[2] * varpi * q - m.a[3] * p;
  f[1] = m.a[4] * p * r + m.a[5] * varpi * p - m.a[6] * q;
  f[2] = m.a[7] * p * q - m.a[8] * r;
}

// eps, d(eps)/dt and s = d(eps)/dt + c eps (12), (17); ERRATA item 15.
template <class T>
inline AttitudeErrors<T> attitude_errors(const T (&x)[12], const AttitudeTarget<T>& d,
                                         const T (&c)[3]) noexcept {
  const T two_pi = T(6.283185307179586);
  AttitudeErrors<T> e;  // every entry set below (no zero fill: a memset call on the target)
  for (int i = 0; i < 3; ++i) {
    T eps = d.angle[i] - x[2 * i];
    // The yaw error wrapped to [-pi, pi]; remainder returns eps unchanged inside that range,
    // so it is only called outside it (it is the slowest operation of the update).
    if (i == 2 && std::fabs(eps) > T(0.5) * two_pi) eps = std::remainder(eps, two_pi);
    e.error[i] = eps;
    e.error_rate[i] = d.rate[i] - x[2 * i + 1];
    e.surface[i] = e.error_rate[i] + c[i] * eps;
  }
  return e;
}

// The equivalent control of (13)-(14): u_eq,i = chi_d'' + c_i d(eps_i)/dt - f_i(x), the input
// that holds ds_i/dt = 0 on the model. Both attitude laws add their own term to it.
template <class T>
inline AttitudeErrors<T> equivalent_control(const ModelCoefficients<T>& m, const T (&x)[12],
                                            T varpi, const AttitudeTarget<T>& d,
                                            const T (&c)[3], T (&u_eq)[3]) noexcept {
  const AttitudeErrors<T> e = attitude_errors(x, d, c);
  T f[3];
  attitude_drift(m, x, varpi, f);
  for (int i = 0; i < 3; ++i) u_eq[i] = d.acceleration[i] + c[i] * e.error_rate[i] - f[i];
  return e;
}

template <class T>
class AttitudeSmc {
 public:
  AttitudeSmc() noexcept = default;
  AttitudeSmc(const ModelCoefficients<T>& model, const T (&c)[3], const T (&k)[3],
              Switching switching, T boundary_layer) noexcept {
    const T none[3] = {T(0), T(0), T(0)};
    configure(model, c, k, none, switching, boundary_layer);
  }

  void configure(const ModelCoefficients<T>& model, const T (&c)[3], const T (&k)[3],
                 Switching switching, T boundary_layer) noexcept {
    const T none[3] = {T(0), T(0), T(0)};
    configure(model, c, k, none, switching, boundary_layer);
  }

  // eta [1/s]: the proportional reaching term (0: the paper's law).
  void configure(const ModelCoefficients<T>& model, const T (&c)[3], const T (&k)[3],
                 const T (&eta)[3], Switching switching, T boundary_layer) noexcept {
    model_ = model;
    for (int i = 0; i < 3; ++i) { c_[i] = c[i]; k_[i] = k[i]; eta_[i] = eta[i]; }
    switching_ = switching;
    boundary_layer_ = boundary_layer;
  }

  // U1..U3 of (43) into u; returns the errors and surfaces it used.
  AttitudeErrors<T> compute(const T (&x)[12], T varpi, const AttitudeTarget<T>& target,
                            T (&u)[3]) const noexcept {
    const AttitudeErrors<T> e = equivalent_control(model_, x, varpi, target, c_, u);
    for (int i = 0; i < 3; ++i) {
      u[i] += k_[i] * switching_function(switching_, e.surface[i], boundary_layer_) +
              eta_[i] * e.surface[i];
    }
    return e;
  }

 private:
  ModelCoefficients<T> model_{};
  T c_[3] = {};
  T k_[3] = {};
  T eta_[3] = {};
  Switching switching_ = Switching::kSign;
  T boundary_layer_ = T(0);
};

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_ATTITUDE_SMC_HPP
