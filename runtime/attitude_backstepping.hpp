// The "standard backstepping controller" the paper compares against (Section V, Figs. 3,
// 5-8). The paper does not give it (ERRATA, "values the paper leaves out"); rotorforge uses
// the same position loop and desired attitude as the sliding-mode design and, per axis,
// the classical two-step backstepping attitude law without a switching term:
//   e1 = eps = chi_d - chi
//   e2 = d(eps)/dt + c e1                      (= s of (12); the virtual rate error)
//   V  = e1^2 / 2 + e2^2 / 2
//   U  = chi_d'' + c d(eps)/dt - f(x) + e1 + k_bs e2
// with f the drift of (9) corrected (see attitude_smc.hpp). On the model
//   de1/dt = e2 - c e1,  de2/dt = -e1 - k_bs e2,  so  dV/dt = -c e1^2 - k_bs e2^2.
// It differs from (43) in the e1 coupling term and in using k_bs e2 instead of k sw(s);
// with no discontinuous term, model errors show up directly as tracking errors.
#ifndef ROTORFORGE_RUNTIME_ATTITUDE_BACKSTEPPING_HPP
#define ROTORFORGE_RUNTIME_ATTITUDE_BACKSTEPPING_HPP

#include "runtime/attitude_smc.hpp"
#include "runtime/vehicle.hpp"

namespace rotorforge {

template <class T>
class AttitudeBackstepping {
 public:
  AttitudeBackstepping() noexcept = default;
  AttitudeBackstepping(const ModelCoefficients<T>& model, const T (&c)[3],
                       const T (&k_bs)[3]) noexcept {
    configure(model, c, k_bs);
  }

  void configure(const ModelCoefficients<T>& model, const T (&c)[3], const T (&k_bs)[3]) noexcept {
    model_ = model;
    for (int i = 0; i < 3; ++i) { c_[i] = c[i]; k_bs_[i] = k_bs[i]; }
  }

  // U1..U3 into u; returns e1 (error), d(eps)/dt and e2 (surface).
  AttitudeErrors<T> compute(const T (&x)[12], T varpi, const AttitudeTarget<T>& target,
                            T (&u)[3]) const noexcept {
    const AttitudeErrors<T> e = equivalent_control(model_, x, varpi, target, c_, u);
    for (int i = 0; i < 3; ++i) u[i] += e.error[i] + k_bs_[i] * e.surface[i];
    return e;
  }

 private:
  ModelCoefficients<T> model_{};
  T c_[3] = {};
  T k_bs_[3] = {};
};

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_ATTITUDE_BACKSTEPPING_HPP
