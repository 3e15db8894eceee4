// Flying one scenario of a spec with one of the controllers: the glue between the spec,
// the runtime controller (the one source of the control laws) and the simulator.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "design/runs/observed_controller.hpp"
#include "design/runs/rotor_fault_controller.hpp"
#include "design/sim/input_replay.hpp"
#include "design/sim/simulator.hpp"
#include "design/spec/spec.hpp"

namespace rotorforge::runs {

enum class ControllerKind { kBsmc, kBackstepping, kOpenLoop };

const char* to_string(ControllerKind k) noexcept;
// Throws InputError(field) for an unknown name.
ControllerKind parse_controller_kind(const std::string& name, const std::string& field);

struct RunOptions {
  ControllerKind controller = ControllerKind::kBsmc;
  model::PlantModel plant = model::PlantModel::kDesign;
  bool record_trace = true;
  // With record_trace: stream the trace to this file instead of holding it (sim::Trace).
  std::string trace_file;
  const std::vector<sim::InputSample>* inputs = nullptr;  // for kOpenLoop
  // When set, the controller flies with this fault observer (scenarios with a fault).
  const TakeoffObserverGains* observer = nullptr;
  // When set, the rotor-loss scenarios fly with this all-rotor observer (a design's
  // rotor_observer block) instead of the one designed for the spec's vehicle.
  const RotorObserverGains* rotor_observer = nullptr;
  // When set, the plant's rotors lag with this time constant [s] (0: none) instead of the
  // spec's (plant.motor_lag, vehicle.motor_time_constant): a campaign draw's. The controller
  // is the spec's either way.
  std::optional<double> motor_time_constant;
};

sim::SimulationOptions simulation_options(const spec::Spec& spec, const RunOptions& opt);
// The same for one scenario: its own plant model when it names one.
sim::SimulationOptions simulation_options(const spec::Spec& spec, const sim::Scenario& scenario, const RunOptions& opt);
// The runtime controller's configuration for a scenario (kBsmc or kBackstepping) with gains.
ControllerConfig<double> controller_config(const spec::Spec& spec, const ControllerGains<double>& gains,
                                           const sim::Scenario& scenario, const RunOptions& opt);

// Runs the scenario. The controller is configured from spec.controller (its gains).
sim::SimulationResult run_scenario(const spec::Spec& spec, const sim::Scenario& scenario,
                                   const RunOptions& opt);
// The same with explicit gains (the tuner's candidates).
sim::SimulationResult run_scenario(const spec::Spec& spec, const ControllerGains<double>& gains,
                                   const sim::Scenario& scenario, const RunOptions& opt);

// Looks a scenario up by name; InputError naming --scenario with the known names otherwise.
const sim::Scenario& scenario_by_name(const spec::Spec& spec, const std::string& name);

}  // namespace rotorforge::runs
