// Start gains from the vehicle's authority and the sample period (a pole-placement rule), so
// that tuning starts from a design that is flyable on the vehicle at hand and not from a
// hand-picked spec value (tuning.start: rule; `spec` starts from the spec's gains).
//
// Per attitude axis i, with A_i the torque authority at hover (design/model/authority.hpp):
//   omega_i = min( sqrt(A_i / e_lin), 0.05 / h )
// the bandwidth at which an attitude error of e_lin = 0.01 rad already asks for the full
// authority (beyond it the loop saturates; below it it stays linear), capped at a twentieth
// of the sample rate and, when the plant flies the motors' lag T_m (plant.motor_lag), at
// 0.5 / T_m (the lag's pole then costs atan(0.5) = 27 degrees of phase at the bandwidth). The SMC gets both surface poles there (c_i = eta_i = omega_i: s = e' +
// c e and s' = -eta s on the model), the backstepping law k_bs_i = omega_i, the switching
// gain k_i = A_i / 30 with a boundary layer Phi = omega_i e_lin / 6 (a small, smooth term on
// top of the linear reaching law).
// Position loop: rho = omega_roll / 6 on every channel (the loop z'' + 2 rho z' + (1 + rho^2) z
// = 0 of (40) six times slower than the attitude loop), integral lambda = rho^2 / 4 (a slow
// third pole), command filter omega_n = 0.8 omega_roll with zeta = 1 (derivatives of the
// desired angle up to the attitude bandwidth); with the feedforward split (a spec's
// command_filter.feedforward_frequency > 0) the reference's part at 4 omega_roll and the rest
// at 0.25 omega_roll. Yaw governor: a third of the yaw authority
// at omega_yaw / 5.
#pragma once

#include "design/spec/spec.hpp"
#include "runtime/gains.hpp"

namespace rotorforge::tuning {

struct StartGains {
  ControllerGains<double> gains{};
  double yaw_governor_acceleration = 0, yaw_governor_frequency = 0;
  double attitude_bandwidth[3] = {0, 0, 0};  // omega_i [rad/s]
};

StartGains start_gains(const spec::Spec& spec);

}  // namespace rotorforge::tuning
