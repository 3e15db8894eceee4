// The benchmarks' common starting point: the built-in paper spec (examples/paper.yaml,
// Table 1 case 1, sign switching, 1 ms RK4 step and sample period), its scenarios, and the
// runtime controller configuration it gives for scenario paper-I.
#pragma once

#include "design/sim/scenario.hpp"
#include "design/spec/spec.hpp"
#include "runtime/controller.hpp"

namespace rotorforge::bench {

// Loaded once; every benchmark sees the same spec.
const spec::Spec& paper_spec();
// The spec's scenario of that name (paper-I, paper-II, paper-III, ...).
const sim::Scenario& paper_scenario(const char* name);
// The sliding-mode controller of Section III configured as run_scenario does for paper-I.
ControllerConfig<double> paper_controller_config();

}  // namespace rotorforge::bench
