// A tuning spec small enough for unit tests: scenarios of 3 s (metrics window [0.5, 3] s),
// scenario III shortened too (the Monte Carlo draws start from it), a slow start for the
// position loop (rho = 0.5, inside the tuning bounds) so that tuning has something to find,
// and small budgets.
#pragma once

#include <string>

#include "design/spec/spec.hpp"

namespace rotorforge::testing {

inline std::string short_spec_yaml(const std::string& tuning_extra = "", const std::string& top_extra = "") {
  return R"(simulation:
  duration: 3.0
  window: [0.5, 3.0]
controller:
  rho: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5]
scenarios:
  - name: short-I
    base: paper-I
    duration: 3.0
  - name: short-II
    base: paper-II
    duration: 3.0
  - name: paper-III
    base: paper-III
    duration: 3.0
tuning:
  scenarios: [short-I, short-II]
  monte_carlo: 1
  budget: 40
  threads: 1
  ipopt_iterations: 2
)" + tuning_extra + top_extra;
}

inline spec::Spec short_spec(const std::string& tuning_extra = "", const std::string& top_extra = "") {
  return spec::load_spec_text(short_spec_yaml(tuning_extra, top_extra), "short.yaml");
}

}  // namespace rotorforge::testing
