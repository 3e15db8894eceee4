// The faults an observer is chosen against (observer_selection.hpp): the step schedule of
// Fig. 9, a ramp (a fault that grows, where law (49)'s constant-fault assumption df/dt = 0
// fails for good) and sines of several frequencies (Fig. 10's 1.5 sin t and its neighbours).
#pragma once

#include <string>
#include <vector>

#include "design/sim/fault.hpp"

namespace rotorforge::observer {

struct FaultSignal {
  std::string name;
  sim::FaultSpec base;      // steps or sine (design/sim/fault.hpp)
  double ramp_slope = 0.0;  // plus ramp_slope * (t - ramp_start) from ramp_start on [m/s^3]
  double ramp_start = 0.0;  // [s]

  double value(double t) const noexcept;
};

// steps (Fig. 9), ramp 0.1 (t - 2) m/s^2, 1.5 sin(w t) for w = 0.5, 1, 2 rad/s.
std::vector<FaultSignal> selection_signals();

}  // namespace rotorforge::observer
