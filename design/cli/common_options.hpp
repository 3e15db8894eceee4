// Pieces several commands share: loading a spec with a gains.json on top, parsing the
// --plant option, and running a scenario with the observer when the scenario has a fault.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "codegen/design.hpp"
#include "design/lmi/design_observer.hpp"
#include "design/runs/rotor_observer_design.hpp"
#include "design/runs/run_scenario.hpp"
#include "design/spec/spec.hpp"

namespace rotorforge::cli {

// Loads SPEC (or the built-in spec when empty), then, when gains_file is not empty, replaces
// the controller gains by the `controller:` block of that gains.json (InputError naming the
// field when a gain is missing, of the wrong size or outside the table's bounds).
spec::Spec load_spec_with_gains(const std::string& spec_file, const std::string& gains_file);
void apply_gains_json(spec::Spec& s, const std::string& json_text, const std::string& file);

model::PlantModel parse_plant(const std::string& name);

// --budget, --seed, --threads of `tune` and `design`. Plain values and the options' counts:
// CLI11 2.1 silently drops a negative number given to a std::optional option, which would
// hide `--threads -1`.
struct TuningOverrides {
  long budget_value = 0;
  long long seed_value = 0;
  int threads_value = 0;
  CLI::Option* budget = nullptr;
  CLI::Option* seed = nullptr;
  CLI::Option* threads = nullptr;
};
void add_tuning_overrides(CLI::App* command, TuningOverrides& o);
// Checks the given overrides (the loader never saw them) and applies them to s.tuning.
void apply_tuning_overrides(const TuningOverrides& o, spec::Spec& s);

// The measurement noise of an observer problem (observer.measurement_noise) into the gains the
// noisy fault scenarios fly with.
void set_measurement_noise(const observer::ObserverProblem& p, runs::TakeoffObserverGains& g);

// A designed take-off observer (2 states, 1 input, 2 outputs, 1 fault; InputError otherwise)
// in the runtime's arrays, with its problem's measurement noise.
runs::TakeoffObserverGains takeoff_gains(const observer::ObserverDesign& d);

// Designs the spec's observer (LMI + certificate) as the take-off observer the fault
// scenarios fly; law overridable ("" = the spec's). NoSolution when the LMI has no answer.
runs::TakeoffObserverGains takeoff_observer(const spec::Spec& s, const std::string& observer_law);

// A design.json flown as shipped (`simulate --design`): its gains and sample period replace
// the spec's, and its observer, when it has one, is the one the fault scenarios fly, with the
// very matrices the header bakes in (never designed again). InputError for a malformed file
// or an observer of other sizes than the take-off observer the fault scenarios fly. When
// `rotors` is given, it receives the design's rotor_observer block (none: nullopt), the
// all-rotor observer the rotor-loss scenarios then fly instead of designing their own.
std::optional<runs::TakeoffObserverGains> apply_design_json(spec::Spec& s, const std::string& design_file,
                                                            std::optional<runs::RotorObserverGains>* rotors = nullptr);

// The all-rotor observer designed for a vehicle and sample period as design.json's
// rotor_observer block, and the block back in the runtime's arrays (the same numbers).
codegen::RotorObserverBlock rotor_observer_block(const runs::RotorObserverDesign& r, double sample_period);
runs::RotorObserverGains rotor_observer_gains(const codegen::RotorObserverBlock& b);

// Runs a scenario; scenarios with a thrust fault fly with the fault observer of the spec's
// observer block (law overridable by observer_law, "" = the spec's), or with `shipped` when
// given (a design's observer).
sim::SimulationResult run_with_observer(const spec::Spec& s, const sim::Scenario& sc,
                                        const runs::RunOptions& ro, const std::string& observer_law,
                                        const runs::TakeoffObserverGains* shipped = nullptr);

}  // namespace rotorforge::cli
