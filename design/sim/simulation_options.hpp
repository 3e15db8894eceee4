// How the simulator flies a scenario (the scalar and the batched engine alike).
#pragma once

#include <array>
#include <limits>
#include <string>

#include "design/model/plant.hpp"

namespace rotorforge::sim {

struct SimulationOptions {
  double step = 1e-3;            // RK4 step [s]
  double control_period = 1e-3;  // controller sample period [s], a multiple of step
  model::PlantModel plant = model::PlantModel::kDesign;
  std::array<double, 2> window = {5.0, 20.0};
  double divergence_bound = 50.0;  // position error [m] beyond which the run diverged
  double trace_period = 0.01;      // [s]; 0 records no trace
  std::string controller_name;
  // true: the plant receives the squared rotor speeds that the command's U asks for through
  // the nominal mixer, negative ones included (the paper's model (9) has no rotor limits);
  // false: the command's clipped rotor_speed_squared, as a real vehicle would.
  bool ideal_actuators = true;
  // The rotors' physical range [rad/s] when the actuators are not ideal: whatever a
  // controller commands, a rotor turns within it (max infinity: no upper limit).
  double max_rotor_speed = std::numeric_limits<double>::infinity();
  double min_rotor_speed = 0.0;
  double transient = 2.0;  // [s]: saturation after this counts in saturation_fraction_after_transient
  // The rotors' first-order lag T_m [s] (design/model/motor_lag.hpp), with clipped actuators
  // only; 0: the rotors turn at once at what they are given. The rotors start at the first
  // command's speeds (a vehicle that was already flying).
  double motor_time_constant = 0.0;
  // When set (and trace_period > 0), the trace is streamed to this file as it is recorded
  // (Trace::stream_to) instead of held in memory.
  std::string trace_file;
};

}  // namespace rotorforge::sim
