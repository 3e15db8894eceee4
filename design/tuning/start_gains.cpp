#include "design/tuning/start_gains.hpp"

#include <algorithm>
#include <cmath>

#include "design/model/authority.hpp"

namespace rotorforge::tuning {

StartGains start_gains(const spec::Spec& spec) {
  constexpr double kLinearError = 0.01;  // e_lin [rad]
  const model::Authority a = model::authority(spec.vehicle, spec.controller.max_rotor_speed, spec.controller.min_rotor_speed);
  StartGains s;
  s.gains = spec.controller.gains;
  double cap = 0.05 / spec.controller.sample_period;
  // A lagging motor (plant.motor_lag) is a pole at 1/T_m inside the attitude loop: keep the
  // loop's poles at half of it, where the lag costs 27 degrees of phase.
  if (spec.motor_lag && spec.vehicle.motor_time_constant > 0) cap = std::min(cap, 0.5 / spec.vehicle.motor_time_constant);
  for (int i = 0; i < 3; ++i) {
    const double A = std::isfinite(a.torque[i]) && a.torque[i] > 0 ? a.torque[i] : 100.0;
    const double w = std::min(std::sqrt(A / kLinearError), cap);
    s.attitude_bandwidth[i] = w;
    s.gains.c[i] = w;
    s.gains.eta[i] = w;
    s.gains.k_bs[i] = w;
    s.gains.k[i] = A / 30.0;
  }
  const double w_roll = std::min(s.attitude_bandwidth[0], s.attitude_bandwidth[1]);
  s.gains.boundary_layer = w_roll * kLinearError / 6.0;
  const double rho = w_roll / 6.0;
  for (double& r : s.gains.rho) r = rho;
  for (double& l : s.gains.integral) l = rho * rho / 4.0;
  s.gains.filter_frequency = 0.8 * w_roll;
  // With the feedforward split (runtime/controller.hpp, step 3) the reference's part of the
  // desired angle is smooth: its filter at 4x the attitude bandwidth lags it by a few
  // milliseconds, while the rest, which carries the measured velocities and with them every
  // disturbance, is filtered at a quarter of it.
  if (spec.controller.gains.feedforward_frequency > 0) {
    s.gains.feedforward_frequency = 4.0 * w_roll;
    s.gains.filter_frequency = 0.25 * w_roll;
  }
  s.gains.filter_damping = 1.0;
  const double A_yaw = std::isfinite(a.torque[2]) && a.torque[2] > 0 ? a.torque[2] : 0.0;
  s.yaw_governor_acceleration = A_yaw / 3.0;
  s.yaw_governor_frequency = s.attitude_bandwidth[2] / 5.0;
  return s;
}

}  // namespace rotorforge::tuning
