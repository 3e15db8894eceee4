// How well an all-rotor fault observer (design/runs/rotor_fault_controller.hpp) estimates
// the additive faults on U1..U3 and the vertical acceleration after a rotor loss.
//
// Settling of channel i: the first time after the loss from which |f_hat_i - f_i| stays
// within 5 % of max |f_i| (the fault's size on that channel, which follows the rotor's
// speed); a channel the loss does not reach (max |f_i| below 1e-6 of the largest channel's,
// e.g. roll for a rotor on the x axis of a plus frame) has no settling time. The RMS error
// is over [loss + 2 s, end], after the settling the design aims at (1.5 s).
#pragma once

#include <array>
#include <vector>

namespace rotorforge::sim {

struct InputFaultMetrics {
  bool present = false;
  double onset = 0.0;                           // the loss's time [s]
  std::array<double, 4> max_fault{};            // max |f_i| after the onset
  std::array<double, 4> settling_time{};        // [s] after the onset; NaN: never, or no fault on i
  std::array<double, 4> rms_error{};            // over [onset + 2 s, end]; NaN without samples
};

class InputFaultAccumulator {
 public:
  explicit InputFaultAccumulator(double onset) : onset_(onset) {}
  void on_sample(double t, const double (&f)[4], const std::array<double, 4>& f_hat);
  InputFaultMetrics finish() const;

 private:
  struct Sample {
    double t;
    std::array<double, 4> f, f_hat;
  };
  double onset_;
  std::vector<Sample> samples_;  // after the onset only (at most one per control step)
};

}  // namespace rotorforge::sim
