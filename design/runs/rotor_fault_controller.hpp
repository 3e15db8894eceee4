// The controller flying with the all-rotor fault observer (design/lmi/rotor_fault_model.hpp):
// an 8-state observer of the attitude and altitude channels estimates an additive fault on
// each of U1..U4 from the measured state and the inputs the rotors were given; with
// compensation on, the controller subtracts the estimates (fault-tolerant flight).
//
// The estimator (its known input, the delivered U under the rotor limits, the thrust-tilt
// correction of f4) is the runtime's RotorFaultEstimator (runtime/rotor_fault_estimator.hpp),
// the code the generated header's FaultTolerantController runs; this class only puts it
// beside the runtime Controller and keeps the estimates in the simulator's form.
#pragma once

#include <array>

#include "design/runs/observer_arrays.hpp"
#include "runtime/controller.hpp"
#include "runtime/fault_observer.hpp"
#include "runtime/rotor_fault_estimator.hpp"

namespace rotorforge::runs {

// The designed observer: 8 states, 4 inputs, 8 outputs, 4 faults.
using RotorObserverGains = ObserverArrays<8, 4, 8, 4, FaultLaw::kFast>;

class RotorFaultController {
 public:
  RotorFaultController(const ControllerConfig<double>& config, const RotorObserverGains& g, bool compensate)
      : ctrl_(config), estimator_(config), compensate_(compensate) {
    configured_ = estimator_.configure(g.A.data(), g.B.data(), g.C.data(), g.E.data(), g.L.data(),
                                       g.gamma_f.data(), g.sigma, config.sample_period, g.law);
  }
  bool configured() const noexcept { return configured_; }

  Command<double> update(const double (&x)[12], const Reference<double>& r) noexcept {
    const Command<double> cmd = estimator_.fly(ctrl_, x, r, compensate_);
    const double* f_hat = estimator_.fault_estimate();
    for (int i = 0; i < 4; ++i) estimate_[i] = f_hat[i];
    return cmd;
  }
  // The estimates of the additive faults on U1..U3 and of the vertical acceleration fault.
  const std::array<double, 4>& input_fault_estimates() const noexcept { return estimate_; }
  double yaw_target() const noexcept { return ctrl_.yaw_target(); }

 private:
  Controller<double> ctrl_;
  RotorFaultEstimator<double> estimator_;
  bool compensate_;
  bool configured_ = false;
  std::array<double, 4> estimate_ = {0, 0, 0, 0};
};

}  // namespace rotorforge::runs
