// Flying up to sim::kBatchLanes scenarios of a spec at once on the batched engine
// (design/sim/batch_simulator.hpp): each with the controller run_scenario would give it, and
// the metrics run_scenario would return, bit for bit. For campaigns, whose draws fly one base
// scenario perturbed per draw.
#pragma once

#include <vector>

#include "design/runs/run_scenario.hpp"
#include "design/sim/batch_simulator.hpp"

namespace rotorforge::runs {

// scenarios[l] flies with options[l] (controller kBsmc or kBackstepping, no trace; lanes
// of one controller kind and either all with or all without an observer) and the spec's
// gains. Throws as run_scenario does, and std::invalid_argument for lanes that cannot share
// a time loop (sim::simulate_batch).
std::vector<sim::Metrics> run_scenario_batch(const spec::Spec& spec, const std::vector<sim::Scenario>& scenarios,
                                             const std::vector<RunOptions>& options);

}  // namespace rotorforge::runs
