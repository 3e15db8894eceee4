// A design small enough for the reliability tests that still runs every tuning stage
// (global, local, Ipopt): two 2 s scenarios, one Monte Carlo draw, a budget of 12 and one
// Ipopt iteration. No vehicle: the tests add the paper's (with_paper_vehicle).
#pragma once

namespace rotorforge::testing {

inline constexpr const char* kSmallDesignSpec = R"(simulation:
  duration: 2.0
  window: [0.5, 2.0]
scenarios:
  - name: short-I
    base: paper-I
    duration: 2.0
  - name: short-III
    base: paper-III
    duration: 2.0
tuning:
  scenarios: [short-I, short-III]
  monte_carlo: 1
  budget: 12
  ipopt: true
  ipopt_iterations: 1
)";

}  // namespace rotorforge::testing
