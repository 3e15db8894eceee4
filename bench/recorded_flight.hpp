// States and references along a real closed-loop flight of scenario paper-I, recorded once
// at every control instant. The per-call benchmarks (Controller::update, one RK4 step)
// replay them in a cycle: a constant input would let the branch predictor and the command
// filters settle into a state no flight ever has.
#pragma once

#include <array>
#include <vector>

#include "runtime/types.hpp"

namespace rotorforge::bench {

struct FlightSamples {
  std::vector<std::array<double, kStateSize>> state;
  std::vector<Reference<double>> reference;
  std::vector<std::array<double, 4>> rotor_speed_squared;  // what the plant received
};

// The first `samples` control instants of paper-I (1 ms apart), flown with the runtime
// controller on the design plant exactly as the simulator does (ideal actuators).
const FlightSamples& paper_flight(int samples = 4096);

}  // namespace rotorforge::bench
