// What firmware sends to the motors, from the squared rotor speeds W_i = Omega_i^2 that the
// allocation gives (Command::rotor_speed_squared):
//   rotor speed   Omega_i = sqrt(W_i)                                   [rad/s]
//   thrust        T_i = kappa_i W_i                                     [N]
//   command       c_i in [0, 1], the normalised motor command whose thrust is T_i through
//                 the thrust curve of PX4's THR_MDL_FAC (factor a in [0, 1]):
//                   T(c) = T_max,i ((1 - a) c + a c^2),  T_max,i = kappa_i Omega_max^2,
//                 inverted exactly: with t = T_i / T_max,i,
//                   c = 2 t / ((1 - a) + sqrt((1 - a)^2 + 4 a t)),
//                 the root of a c^2 + (1 - a) c - t = 0 in [0, 1], written so that it has no
//                 cancellation for small a and is c = t at a = 0.
// Without a rotor speed limit (Omega_max infinite) there is no full-scale thrust and the
// command is 0. Computed on demand (Controller::motor_outputs), not in every update(): it
// costs four square roots that a firmware driving its ESCs by Omega^2 does not need.
#ifndef ROTORFORGE_RUNTIME_MOTOR_OUTPUTS_HPP
#define ROTORFORGE_RUNTIME_MOTOR_OUTPUTS_HPP

#include <cmath>

#include "runtime/vehicle.hpp"

namespace rotorforge {

template <class T>
struct MotorOutputs {
  T rotor_speed[4];  // Omega_i [rad/s]
  T thrust[4];       // T_i [N]
  T command[4];      // c_i in [0, 1], through the thrust curve
};

template <class T>
class MotorModel {
 public:
  MotorModel() noexcept = default;

  // max_rotor_speed [rad/s]; infinity: no limit (the command is then 0).
  void configure(const VehicleParams<T>& p, T max_rotor_speed) noexcept {
    const bool bounded = std::isfinite(max_rotor_speed) && max_rotor_speed > T(0);
    for (int i = 0; i < 4; ++i) {
      kappa_[i] = p.rotor_thrust_coefficient[i];
      inv_max_thrust_[i] = bounded ? T(1) / (kappa_[i] * max_rotor_speed * max_rotor_speed) : T(0);
      max_thrust_[i] = bounded ? kappa_[i] * max_rotor_speed * max_rotor_speed : T(0);
    }
    a_ = p.thrust_curve;
  }

  MotorOutputs<T> outputs(const T (&w)[4]) const noexcept {
    using std::sqrt;
    MotorOutputs<T> o{};
    for (int i = 0; i < 4; ++i) {
      const T wi = w[i] > T(0) ? w[i] : T(0);
      o.rotor_speed[i] = sqrt(wi);
      o.thrust[i] = kappa_[i] * wi;
      o.command[i] = command_for(o.thrust[i] * inv_max_thrust_[i]);
    }
    return o;
  }

  // The thrust curve itself: T_i(c) [N] of command c in [0, 1] (firmware-side motor models,
  // tests).
  T thrust_of_command(int i, T c) const noexcept { return max_thrust_[i] * ((T(1) - a_) * c + a_ * c * c); }
  T max_thrust(int i) const noexcept { return max_thrust_[i]; }
  T curve_factor() const noexcept { return a_; }

 private:
  // c of thrust fraction t, clamped to [0, 1].
  T command_for(T t) const noexcept {
    using std::sqrt;
    if (!(t > T(0))) return T(0);
    if (t >= T(1)) return T(1);
    const T b = T(1) - a_;
    return T(2) * t / (b + sqrt(b * b + T(4) * a_ * t));
  }

  T kappa_[4] = {};
  T max_thrust_[4] = {};
  T inv_max_thrust_[4] = {};
  T a_ = T(0);
};

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_MOTOR_OUTPUTS_HPP
