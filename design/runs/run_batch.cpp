#include "design/runs/run_batch.hpp"

#include <stdexcept>

#include "design/common/errors.hpp"

namespace rotorforge::runs {

namespace {

template <class Ctrl>
std::vector<sim::Metrics> fly(const spec::Spec& spec, const std::vector<sim::Scenario>& scenarios,
                              std::vector<Ctrl>& controllers, const std::vector<sim::SimulationOptions>& so) {
  std::vector<sim::BatchRun<Ctrl>> runs(scenarios.size());
  for (std::size_t l = 0; l < runs.size(); ++l) runs[l] = {&scenarios[l], &controllers[l], &so[l]};
  return sim::simulate_batch(runs, spec.vehicle);
}

}  // namespace

std::vector<sim::Metrics> run_scenario_batch(const spec::Spec& spec, const std::vector<sim::Scenario>& scenarios,
                                             const std::vector<RunOptions>& options) {
  const std::size_t n = scenarios.size();
  if (options.size() != n) throw std::invalid_argument("run_scenario_batch: one RunOptions per scenario");
  if (n == 0) return {};
  // A plant that changes during the run (a rotor loss, flown with the all-rotor observer) is
  // not one the batched plant holds: such a batch is flown lane by lane by the scalar
  // engine, whose results the batched engine's equal anyway.
  for (const sim::Scenario& sc : scenarios) {
    if (!sc.rotor_loss.active()) continue;
    std::vector<sim::Metrics> out;
    for (std::size_t l = 0; l < n; ++l) {
      RunOptions o = options[l];
      o.record_trace = false;
      out.push_back(run_scenario(spec, scenarios[l], o).metrics);
    }
    return out;
  }
  const bool observed = options[0].observer != nullptr;
  std::vector<sim::SimulationOptions> so;
  std::vector<ControllerConfig<double>> configs;
  for (std::size_t l = 0; l < n; ++l) {
    RunOptions o = options[l];
    if (o.controller == ControllerKind::kOpenLoop || o.controller != options[0].controller ||
        (o.observer != nullptr) != observed)
      throw std::invalid_argument("run_scenario_batch: lanes need one closed-loop controller kind");
    o.record_trace = false;
    so.push_back(simulation_options(spec, scenarios[l], o));
    configs.push_back(controller_config(spec, spec.controller.gains, scenarios[l], o));
  }
  if (observed) {
    std::vector<ObservedController> ctrls;
    ctrls.reserve(n);
    for (std::size_t l = 0; l < n; ++l) {
      ctrls.emplace_back(configs[l], *options[l].observer, scenarios[l].fault_compensation,
                         scenarios[l].observer_noise);
      if (!ctrls.back().configured())
        throw InputError(spec.file, spec.observer_line, "observer", "the designed observer could not be configured");
    }
    return fly(spec, scenarios, ctrls, so);
  }
  std::vector<Controller<double>> ctrls;
  ctrls.reserve(n);
  for (std::size_t l = 0; l < n; ++l) ctrls.emplace_back(configs[l]);
  return fly(spec, scenarios, ctrls, so);
}

}  // namespace rotorforge::runs
