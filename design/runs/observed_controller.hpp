// The controller flying with the fault-estimation observer of Section IV on the take-off
// model (58)-(60): y = [z, dz], u = U4 - g, E = [0; 1] (ERRATA item 13). The observer runs
// at the controller's sample period on what the vehicle measures; with compensation on, the
// controller subtracts the estimate in U4 (fault-tolerant take-off, the paper's future work).
// The estimate used at t_k is the one of t_(k-1): the observer's update at t_k needs the
// input applied from t_k on, which is what the controller is computing.
// In a noisy scenario (Scenario::observer_noise) the observer reads y plus band-limited noise
// of the spec's observer.measurement_noise, the generator of scenario III (design/sim/noise.hpp)
// at unit variance, scaled per output; the controller and the plant keep the true state.
#pragma once

#include <array>
#include <cstdint>

#include "design/runs/observer_arrays.hpp"
#include "design/sim/noise.hpp"
#include "runtime/controller.hpp"
#include "runtime/fault_observer.hpp"

namespace rotorforge::runs {

// The designed observer (2 states, 1 input, 2 outputs, 1 fault) and what its measurements
// carry in the noisy scenarios.
struct TakeoffObserverGains : ObserverArrays<2, 1, 2, 1, FaultLaw::kAdaptive> {
  // What the observer's measurements carry in the noisy scenarios: a standard deviation per
  // output [m, m/s] and the hold time of each sample [s] (the spec's observer block).
  std::array<double, 2> noise_std = {0.0, 0.0};
  double noise_sample_time = 0.01;
};

// The observer's own noise stream, apart from the acceleration noise's default seed 1.
constexpr std::uint64_t kMeasurementNoiseSeed = 15;

class ObservedController {
 public:
  ObservedController(const ControllerConfig<double>& config, const TakeoffObserverGains& g, bool compensate,
                     bool noisy = false)
      : ctrl_(config),
        compensate_(compensate),
        gravity_(config.vehicle.gravity),
        period_(config.sample_period),
        noise_std_(g.noise_std),
        noise_(sim::unit_band_limited(g.noise_sample_time, 2, kMeasurementNoiseSeed)),
        noisy_(noisy && (g.noise_std[0] > 0 || g.noise_std[1] > 0)) {
    configured_ = observer_.configure(g.A.data(), g.B.data(), g.C.data(), g.E.data(), g.L.data(), g.gamma_f.data(),
                                      g.sigma, config.sample_period, g.law);
  }
  bool configured() const noexcept { return configured_; }

  Command<double> update(const double (&x)[12], const Reference<double>& r) noexcept {
    if (compensate_) ctrl_.set_thrust_fault_estimate(estimate_);
    const Command<double> cmd = ctrl_.update(x, r);
    double n[6] = {0, 0, 0, 0, 0, 0};
    if (noisy_) noise_.sample(static_cast<double>(steps_++) * period_, n);
    const double y[2] = {x[kZ] + noise_std_[0] * n[0], x[kDZ] + noise_std_[1] * n[1]};
    const double u[1] = {cmd.u[3] - gravity_};
    observer_.update(y, u);
    estimate_ = observer_.fault_estimate()[0];
    return cmd;
  }
  double fault_estimate() const noexcept { return estimate_; }
  double yaw_target() const noexcept { return ctrl_.yaw_target(); }

 private:
  Controller<double> ctrl_;
  FaultObserver<double, 2, 1, 2, 1> observer_;
  bool compensate_;
  bool configured_ = false;
  double gravity_;
  double estimate_ = 0.0;
  double period_;
  std::array<double, 2> noise_std_;
  sim::BandLimitedNoise noise_;
  bool noisy_;
  long steps_ = 0;
};

}  // namespace rotorforge::runs
