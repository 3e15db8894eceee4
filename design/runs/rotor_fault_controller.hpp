// The controller flying with the all-rotor fault observer (design/lmi/rotor_fault_model.hpp):
// an 8-state observer of the attitude and altitude channels estimates an additive fault on
// each of U1..U4 from the measured state and the inputs the rotors were given; with
// compensation on, the controller subtracts the estimates (fault-tolerant flight).
//
// The observer's input is the model's known part of each channel, evaluated at the measured
// state and the delivered command (rotor_fault_model.hpp): with the rotor limits active the
// delivered U is the allocation's (Mixer::to_inputs of the applied Omega^2), not the request.
// As for the take-off observer, the estimate used at t_k is the one of t_(k-1).
#pragma once

#include <array>
#include <cmath>

#include "runtime/controller.hpp"
#include "runtime/fault_observer.hpp"

namespace rotorforge::runs {

// The designed observer in the runtime's row-major arrays (8 states, 4 inputs, 8 outputs,
// 4 faults).
struct RotorObserverGains {
  std::array<double, 64> A, C, L;
  std::array<double, 32> B, E, gamma_f;
  double sigma = 1.0;
  FaultLaw law = FaultLaw::kFast;
};

class RotorFaultController {
 public:
  RotorFaultController(const ControllerConfig<double>& config, const RotorObserverGains& g, bool compensate)
      : ctrl_(config), model_(ModelCoefficients<double>::from(config.vehicle)),
        mixer_(config.vehicle, config.max_rotor_speed, config.min_rotor_speed), compensate_(compensate) {
    configured_ = observer_.configure(g.A.data(), g.B.data(), g.C.data(), g.E.data(), g.L.data(), g.gamma_f.data(),
                                      g.sigma, config.sample_period, g.law);
  }
  bool configured() const noexcept { return configured_; }

  Command<double> update(const double (&x)[12], const Reference<double>& r) noexcept {
    if (compensate_) {
      // f4 is a vertical acceleration; the thrust fault is f4 / (cos phi cos theta).
      const double tilt = std::cos(x[kPhi]) * std::cos(x[kTheta]);
      const double f[4] = {estimate_[0], estimate_[1], estimate_[2], tilt > 0.1 ? estimate_[3] / tilt : estimate_[3]};
      ctrl_.set_input_fault_estimates(f);
    }
    const Command<double> cmd = ctrl_.update(x, r);
    double u[4];
    if (cmd.status & kStatusRotorSaturated) mixer_.to_inputs(cmd.rotor_speed_squared, u);
    else for (int i = 0; i < 4; ++i) u[i] = cmd.u[i];
    const double varpi = mixer_.gyro_speed(cmd.rotor_speed_squared);
    // The known part of each channel: the runtime's drift of (9) (the attitude laws cancel the
    // same terms) without its rate damping, which the model's A holds.
    double f[3];
    attitude_drift(model_, x, varpi, f);
    const double* a = model_.a;
    const double y[8] = {x[kPhi], x[kDPhi], x[kTheta], x[kDTheta], x[kPsi], x[kDPsi], x[kZ], x[kDZ]};
    const double known[4] = {u[0] + f[0] + a[3] * x[kDPhi], u[1] + f[1] + a[6] * x[kDTheta],
                             u[2] + f[2] + a[8] * x[kDPsi],
                             std::cos(x[kPhi]) * std::cos(x[kTheta]) * u[3] - model_.gravity};
    observer_.update(y, known);
    const double* f_hat = observer_.fault_estimate();
    for (int i = 0; i < 4; ++i) estimate_[i] = f_hat[i];
    return cmd;
  }
  // The estimates of the additive faults on U1..U3 and of the vertical acceleration fault.
  const std::array<double, 4>& input_fault_estimates() const noexcept { return estimate_; }
  double yaw_target() const noexcept { return ctrl_.yaw_target(); }

 private:
  Controller<double> ctrl_;
  ModelCoefficients<double> model_;
  Mixer<double> mixer_;
  FaultObserver<double, 8, 4, 8, 4> observer_;
  bool compensate_;
  bool configured_ = false;
  std::array<double, 4> estimate_ = {0, 0, 0, 0};
};

}  // namespace rotorforge::runs
