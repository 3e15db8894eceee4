// What `rotorforge tune` writes: gains.json (the gains under `controller:` in the spec's key
// names, readable by apply_gains_json and `--gains`, plus how they were found),
// history.csv (evaluation, cost, best_cost, stage) and the convergence plot.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "design/spec/spec.hpp"
#include "design/tuning/tuner.hpp"

namespace rotorforge::tuning {

// The `controller:` block: every gain apply_gains_json reads (searched or not).
nlohmann::json gains_block(const ControllerGains<double>& g);

// gains.json. Every field repeats between runs of the same spec, seed and thread count
// except wall_time_s.
nlohmann::json gains_json(const TuningResult& r, const spec::Spec& spec);

std::string history_csv(const TuningResult& r);

// Plots history.csv (already in dir) into dir/convergence.png. Returns false, with a warning
// on stderr, when gnuplot is missing or fails.
bool plot_convergence(const std::string& dir);

}  // namespace rotorforge::tuning
