// Actuator faults on the thrust channel (Section V.B): the step schedule of Fig. 9
// (ERRATA: 1 on [0, 7) s, 1.5 on [7, 20] s, 0.5 after 20 s) and the sine of Fig. 10.
#pragma once

#include <string>
#include <vector>

namespace rotorforge::sim {

struct FaultSpec {
  enum class Kind { kNone, kSteps, kSine };
  Kind kind = Kind::kNone;
  // kSteps: value levels[i] from times[i] on (times ascending, times[0] = 0).
  std::vector<double> times;
  std::vector<double> levels;
  // kSine: amplitude * sin(frequency * t) [m/s^2], frequency [rad/s].
  double amplitude = 0.0;
  double frequency = 1.0;

  static FaultSpec paper_steps();  // Fig. 9
  static FaultSpec paper_sine();   // Fig. 10: 1.5 sin t

  double value(double t) const noexcept;
  // Times at which the fault steps (for settling times); empty for sine and none.
  std::vector<double> step_times() const;
};

const char* to_string(FaultSpec::Kind k) noexcept;
bool parse_fault_kind(const std::string& name, FaultSpec::Kind& out) noexcept;

}  // namespace rotorforge::sim
