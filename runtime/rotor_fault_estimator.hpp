// The all-rotor fault estimator: the 8-state observer of the attitude and altitude channels
// (FaultObserver<T, 8, 4, 8, 4>, fault_observer.hpp) together with the inputs it is fed and
// the estimates it gives back to the controller (fault-tolerant flight).
//
// Model (design/lmi/rotor_fault_model.hpp): an additive fault on each of U1..U4 (any loss of
// rotor effectiveness seen through the allocation (10)). States y = [phi, dphi, theta, dtheta,
// psi, dpsi, z, dz], all measured. With the vehicle's products of rates, gyroscopic term and
// tilt moved into the known input, (9) corrected by ERRATA items 2-5 is exactly
//   d(dphi)/dt   = -a3 dphi   + u1 + f1,   u1 = U1 + f_1(x) + a3 dphi
//   d(dtheta)/dt = -a6 dtheta + u2 + f2,   u2 = U2 + f_2(x) + a6 dtheta
//   d(dpsi)/dt   = -a8 dpsi   + u3 + f3,   u3 = U3 + f_3(x) + a8 dpsi
//   d(dz)/dt     = -a11 dz    + u4 + f4,   u4 = cos(phi) cos(theta) U4 - g
// where f_i(x) is attitude_drift() (attitude_smc.hpp), the drift the attitude laws cancel,
// whose rate damping -a dphi etc. the model's A holds (so it is added back here). f4 is the
// fault's vertical acceleration, cos(phi) cos(theta) times the thrust fault on U4.
//
// The U in u is what the rotors deliver: the request Command::u in normal flight, and when
// the rotor limits are active (kStatusRotorSaturated) the allocation's Mixer::to_inputs of
// the applied Omega^2, since the plant integrates the delivered inputs, not the request. The
// gyroscopic speed varpi is the one of those applied rotor speeds (ERRATA item 1).
//
// Time convention: update(x_k, command_k) is called after the controller step at t_k with
// the command it returned; the estimates then are f^(t_k), and the controller step at
// t_(k+1) subtracts them (the estimate used at t_k is the one of t_(k-1), as for the
// take-off observer). The thrust estimate handed to the controller is f4 / (cos(phi)
// cos(theta)) at the step's measured attitude (f4 itself beyond 84 degrees of tilt, where
// the division would amplify the estimate's noise without bound).
//
// No heap, no exceptions; every member is noexcept. Bad samples are the observer's to reject
// (a non-finite state gives a non-finite known input: the sample is ignored and the
// estimates hold).
#ifndef ROTORFORGE_RUNTIME_ROTOR_FAULT_ESTIMATOR_HPP
#define ROTORFORGE_RUNTIME_ROTOR_FAULT_ESTIMATOR_HPP

#include <cmath>
#include <cstdint>

#include "runtime/attitude_smc.hpp"
#include "runtime/controller.hpp"
#include "runtime/fault_observer.hpp"
#include "runtime/mixer.hpp"
#include "runtime/types.hpp"
#include "runtime/vehicle.hpp"

namespace rotorforge {

template <class T>
class RotorFaultEstimator {
 public:
  static constexpr int kStates = 8;   // [phi, dphi, theta, dtheta, psi, dpsi, z, dz]
  static constexpr int kInputs = 4;   // u1..u4 above
  static constexpr int kOutputs = 8;  // the states, all measured
  static constexpr int kFaults = 4;   // f1..f3 [rad/s^2] on U1..U3, f4 [m/s^2] vertical
  using Observer = FaultObserver<T, kStates, kInputs, kOutputs, kFaults>;

  // The vehicle and rotor limits of the controller it watches (its ControllerConfig): the
  // a_i of (9) for the known input and the mixer for the delivered U.
  explicit RotorFaultEstimator(const ControllerConfig<T>& config) noexcept
      : model_(ModelCoefficients<T>::from(config.vehicle)),
        mixer_(config.vehicle, config.max_rotor_speed, config.min_rotor_speed) {
    clear_estimates();
  }

  // Row-major arrays of the observer design as FaultObserver::configure takes them: a[64],
  // b[32], c[64], e[32], l[64], gamma_f[32] (= Gamma F); sigma, the sample period dt [s] and
  // the fault law. False (and unconfigured: update() then does nothing) on what
  // FaultObserver::configure refuses.
  bool configure(const T* a, const T* b, const T* c, const T* e, const T* l, const T* gamma_f, T sigma, T dt,
                 FaultLaw law) noexcept {
    clear_estimates();
    return observer_.configure(a, b, c, e, l, gamma_f, sigma, dt, law);
  }

  // Estimates back to 0 (the observer to x^ = 0, f^ = 0).
  void reset() noexcept {
    observer_.reset();
    clear_estimates();
  }

  // The estimates to subtract from U1..U4 at the controller step whose measured state is x
  // (Controller::set_input_fault_estimates): f1..f3 as estimated, the thrust fault f4 /
  // (cos(phi) cos(theta)) of (9) (f4 when the tilt is beyond 84 degrees, cos < 0.1).
  void input_fault_estimates(const T (&x)[12], T (&f)[4]) const noexcept {
    const T tilt = std::cos(x[kPhi]) * std::cos(x[kTheta]);
    f[0] = estimate_[0];
    f[1] = estimate_[1];
    f[2] = estimate_[2];
    f[3] = tilt > T(0.1) ? estimate_[3] / tilt : estimate_[3];
  }

  // One observer sample after the controller step at t_k: x the state the step measured,
  // command what it returned.
  void update(const T (&x)[12], const Command<T>& command) noexcept {
    T u[4];
    if (command.status & kStatusRotorSaturated) {
      mixer_.to_inputs(command.rotor_speed_squared, u);
    } else {
      for (int i = 0; i < 4; ++i) u[i] = command.u[i];
    }
    const T varpi = mixer_.gyro_speed(command.rotor_speed_squared);
    T drift[3];
    attitude_drift(model_, x, varpi, drift);
    const T* a = model_.a;
    const T y[kOutputs] = {x[kPhi], x[kDPhi], x[kTheta], x[kDTheta], x[kPsi], x[kDPsi], x[kZ], x[kDZ]};
    const T known[kInputs] = {u[0] + drift[0] + a[3] * x[kDPhi], u[1] + drift[1] + a[6] * x[kDTheta],
                              u[2] + drift[2] + a[8] * x[kDPsi],
                              std::cos(x[kPhi]) * std::cos(x[kTheta]) * u[3] - model_.gravity};
    observer_.update(y, known);
    const T* f_hat = observer_.fault_estimate();
    for (int i = 0; i < kFaults; ++i) estimate_[i] = f_hat[i];
  }

  // One step of fault-tolerant flight: with compensate, the estimates of the last update()
  // are subtracted at this step (input_fault_estimates at x); then the controller's step at
  // x, r and the observer's sample of it. Returns the controller's command.
  Command<T> fly(Controller<T>& controller, const T (&x)[12], const Reference<T>& r, bool compensate) noexcept {
    if (compensate) {
      T f[4];
      input_fault_estimates(x, f);
      controller.set_input_fault_estimates(f);
    }
    const Command<T> command = controller.update(x, r);
    update(x, command);
    return command;
  }

  // f^ of the last update(): f1..f3 [rad/s^2] on U1..U3 and f4 [m/s^2], the vertical
  // acceleration fault (4 entries).
  const T* fault_estimate() const noexcept { return estimate_; }
  bool configured() const noexcept { return observer_.configured(); }
  const Observer& observer() const noexcept { return observer_; }

 private:
  void clear_estimates() noexcept {
    for (int i = 0; i < kFaults; ++i) estimate_[i] = T(0);
  }

  ModelCoefficients<T> model_;
  Mixer<T> mixer_;
  Observer observer_;
  T estimate_[kFaults];
};

template <class T>
constexpr int RotorFaultEstimator<T>::kStates;
template <class T>
constexpr int RotorFaultEstimator<T>::kInputs;
template <class T>
constexpr int RotorFaultEstimator<T>::kOutputs;
template <class T>
constexpr int RotorFaultEstimator<T>::kFaults;

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_ROTOR_FAULT_ESTIMATOR_HPP
