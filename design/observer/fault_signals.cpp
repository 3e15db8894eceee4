#include "design/observer/fault_signals.hpp"

namespace rotorforge::observer {

double FaultSignal::value(double t) const noexcept {
  const double ramp = t > ramp_start ? ramp_slope * (t - ramp_start) : 0.0;
  return base.value(t) + ramp;
}

std::vector<FaultSignal> selection_signals() {
  std::vector<FaultSignal> v;
  v.push_back({"steps", sim::FaultSpec::paper_steps()});
  FaultSignal ramp{"ramp", sim::FaultSpec{}};
  ramp.ramp_slope = 0.1;
  ramp.ramp_start = 2.0;
  v.push_back(ramp);
  for (const double w : {0.5, 1.0, 2.0}) {
    sim::FaultSpec s = sim::FaultSpec::paper_sine();
    s.frequency = w;
    v.push_back({"sine " + std::to_string(w).substr(0, 3) + " rad/s", s});
  }
  return v;
}

}  // namespace rotorforge::observer
