// A tuning spec small enough for unit tests: scenarios of 3 s (metrics window [0.5, 3] s),
// scenario III shortened too (the Monte Carlo draws start from it), a slow start for the
// position loop (rho = 0.5, inside the tuning bounds) so that tuning has something to find,
// and small budgets. Tests change the `tuning:` block by giving its keys again (two-space
// indented YAML lines); those replace the defaults below. The tuner's mechanics are tested on
// the paper's setting (ideal actuators, the spec's start gains); the flyable defaults are
// tested by the design tests.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "design/spec/spec.hpp"

namespace rotorforge::testing {

inline std::string short_spec_yaml(const std::string& tuning_overrides = "") {
  YAML::Node root = YAML::Load(R"(vehicle:
  preset: paper
  max_rotor_speed: 0
plant:
  actuators: ideal
simulation:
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
  start: spec
  scenarios: [short-I, short-II]
  monte_carlo: 1
  budget: 40
  threads: 1
  ipopt_iterations: 2
)");
  if (!tuning_overrides.empty()) {
    const YAML::Node extra = YAML::Load("tuning:\n" + tuning_overrides);
    for (const auto& kv : extra["tuning"]) root["tuning"][kv.first.Scalar()] = kv.second;
  }
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

// tuning.bounds lines of gains that no sampled law of Section III survives: slopes and
// switching gains far beyond what a 1 ms sample period can follow (c h >> 2), position
// gains likewise.
inline std::string unstable_bounds_yaml() {
  return "  bounds:\n"
         "    c: [3000, 5000]\n"
         "    k: [500, 1000]\n"
         "    boundary_layer: [0.002, 0.003]\n"
         "    rho: [2000, 3000]\n";
}

inline spec::Spec short_spec(const std::string& tuning_overrides = "") {
  return spec::load_spec_text(short_spec_yaml(tuning_overrides), "short.yaml");
}

}  // namespace rotorforge::testing
