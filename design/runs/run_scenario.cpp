#include "design/runs/run_scenario.hpp"

#include "design/common/errors.hpp"
#include "design/runs/rotor_observer_design.hpp"
#include "design/spec/key_table.hpp"

namespace rotorforge::runs {

const char* to_string(ControllerKind k) noexcept {
  switch (k) {
    case ControllerKind::kBsmc: return "bsmc";
    case ControllerKind::kBackstepping: return "backstepping";
    case ControllerKind::kOpenLoop: return "openloop";
  }
  return "?";
}

ControllerKind parse_controller_kind(const std::string& name, const std::string& field) {
  if (name == "bsmc") return ControllerKind::kBsmc;
  if (name == "backstepping") return ControllerKind::kBackstepping;
  if (name == "openloop") return ControllerKind::kOpenLoop;
  std::string msg = "unknown controller `" + name + "`; expected bsmc, backstepping or openloop";
  const std::string s = spec::suggest(name, {"bsmc", "backstepping", "openloop"});
  if (!s.empty()) msg += " (did you mean `" + s + "`?)";
  throw InputError("", 0, field, msg);
}

sim::SimulationOptions simulation_options(const spec::Spec& spec, const RunOptions& opt) {
  sim::SimulationOptions o;
  o.step = spec.simulation.step;
  o.control_period = spec.controller.sample_period;
  o.plant = opt.plant;
  o.window = spec.simulation.window;
  o.divergence_bound = spec.simulation.divergence_bound;
  o.trace_period = opt.record_trace ? std::max(spec.simulation.trace_period, o.control_period) : 0.0;
  o.controller_name = to_string(opt.controller);
  o.ideal_actuators = spec.ideal_actuators;
  if (spec.controller.max_rotor_speed > 0) o.max_rotor_speed = spec.controller.max_rotor_speed;
  o.min_rotor_speed = spec.controller.min_rotor_speed;
  o.transient = spec.simulation.transient;
  o.motor_time_constant = opt.motor_time_constant ? *opt.motor_time_constant
                          : spec.motor_lag          ? spec.vehicle.motor_time_constant
                                                    : 0.0;
  if (opt.record_trace) o.trace_file = opt.trace_file;
  return o;
}

sim::SimulationOptions simulation_options(const spec::Spec& spec, const sim::Scenario& scenario, const RunOptions& opt) {
  sim::SimulationOptions so = simulation_options(spec, opt);
  if (scenario.plant) so.plant = *scenario.plant;
  return so;
}

ControllerConfig<double> controller_config(const spec::Spec& spec, const ControllerGains<double>& gains,
                                           const sim::Scenario& scenario, const RunOptions& opt) {
  const AttitudeLaw law =
      opt.controller == ControllerKind::kBsmc ? AttitudeLaw::kSlidingMode : AttitudeLaw::kBackstepping;
  ControllerConfig<double> cfg = spec.controller_config(law, scenario.control_filter);
  cfg.gains = gains;
  return cfg;
}

sim::SimulationResult run_scenario(const spec::Spec& spec, const sim::Scenario& scenario,
                                   const RunOptions& opt) {
  return run_scenario(spec, spec.controller.gains, scenario, opt);
}

sim::SimulationResult run_scenario(const spec::Spec& spec, const ControllerGains<double>& gains,
                                   const sim::Scenario& scenario, const RunOptions& opt) {
  const sim::SimulationOptions so = simulation_options(spec, scenario, opt);
  if (opt.controller == ControllerKind::kOpenLoop) {
    if (!opt.inputs || opt.inputs->empty())
      throw InputError("", 0, "--inputs", "the openloop controller needs --inputs U.csv");
    sim::InputReplay replay(*opt.inputs, spec.vehicle, so.control_period);
    return sim::simulate(scenario, spec.vehicle, replay, so);
  }
  const ControllerConfig<double> cfg = controller_config(spec, gains, scenario, opt);
  if (scenario.rotor_loss.active()) {
    // The all-rotor observer is a shipped design's, or else the vehicle's own (designed here,
    // once per vehicle).
    const RotorObserverGains& gains =
        opt.rotor_observer ? *opt.rotor_observer : rotor_observer_for(spec, cfg.sample_period).gains;
    RotorFaultController ctrl(cfg, gains, scenario.fault_compensation);
    if (!ctrl.configured())
      throw InputError(spec.file, 0, "scenarios", "the all-rotor fault observer could not be configured");
    return sim::simulate(scenario, spec.vehicle, ctrl, so);
  }
  if (opt.observer) {
    ObservedController ctrl(cfg, *opt.observer, scenario.fault_compensation, scenario.observer_noise);
    if (!ctrl.configured())
      throw InputError(spec.file, spec.observer_line, "observer", "the designed observer could not be configured");
    return sim::simulate(scenario, spec.vehicle, ctrl, so);
  }
  Controller<double> ctrl(cfg);
  return sim::simulate(scenario, spec.vehicle, ctrl, so);
}

const sim::Scenario& scenario_by_name(const spec::Spec& spec, const std::string& name) {
  if (const sim::Scenario* s = sim::find_scenario(spec.scenarios, name)) return *s;
  std::vector<std::string> names;
  std::string list;
  for (const auto& s : spec.scenarios) {
    names.push_back(s.name);
    list += (list.empty() ? "" : ", ") + s.name;
  }
  std::string msg = "unknown scenario `" + name + "`";
  const std::string s = spec::suggest(name, names);
  if (!s.empty()) msg += "; did you mean `" + s + "`?";
  throw InputError(spec.file, 0, "--scenario", msg + " Known: " + list);
}

}  // namespace rotorforge::runs
