// The tunable gains of the controller (Section III). Units:
//   c[i]      [1/s]      sliding-surface slopes of (12), (17), (43) (roll, pitch, yaw)
//   k[i]      [rad/s^2]  switching gains of (14), (17), (43)
//   rho[j]    [1/s]      position-loop gains rho1..rho6 of (20)-(40)
//   k_bs[i]   [1/s]      rate-error gains of the standard backstepping attitude law
//   boundary_layer          Phi [rad/s] of sat(s/Phi) and tanh(s/Phi) (switching.hpp)
//   filter_frequency        wn [rad/s] of the desired-angle command filter
//   filter_damping          zeta [-] of that filter
//   control_filter_bandwidth b [rad/s] of the optional b/(s+b) filter on U1..U3
//   eta[i]    [1/s]      proportional reaching terms of the SMC, U_i += eta_i s_i (0: paper)
//   integral[j] [1/s^2]  lambda of the position loop's integral action (0: paper)
//   feedforward_frequency   wn [rad/s] of the filter on the reference's own desired angles
//                           (0: none, the paper: one filter on the whole desired angle;
//                           controller.hpp, step 3)
#ifndef ROTORFORGE_RUNTIME_GAINS_HPP
#define ROTORFORGE_RUNTIME_GAINS_HPP

namespace rotorforge {

template <class T>
struct ControllerGains {
  T c[3];
  T k[3];
  T rho[6];
  T k_bs[3];
  T boundary_layer;
  T filter_frequency;
  T filter_damping;
  T control_filter_bandwidth;
  T eta[3];
  T integral[3];
  T feedforward_frequency;
};

// The spec's default gains (the key table's defaults, the tuner's default start); how they
// were chosen is in docs/tuning.md, "The default gains".
template <class T>
constexpr ControllerGains<T> default_gains() noexcept {
  return ControllerGains<T>{{T(2), T(2), T(2)},
                            {T(0.3), T(0.3), T(0.3)},
                            {T(2), T(2), T(2), T(2), T(2), T(2)},
                            {T(1), T(1), T(1)},
                            T(0.05),
                            T(20),
                            T(1),
                            T(8),
                            {T(0), T(0), T(0)},
                            {T(0), T(0), T(0)},
                            T(0)};
}

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_GAINS_HPP
