#include "design/tuning/evaluator.hpp"

#include <algorithm>

namespace rotorforge::tuning {

Evaluator::Evaluator(const spec::Spec& spec, const std::vector<sim::Scenario>& scenarios,
                     const DecisionSpace& space, const CostSettings& cost, runs::ControllerKind controller,
                     ThreadPool& pool, const runs::TakeoffObserverGains* observer)
    : spec_(spec), scenarios_(scenarios), space_(space), cost_(cost), pool_(pool) {
  run_options_.controller = controller;
  run_options_.plant = spec.plant;
  run_options_.record_trace = false;  // the metrics are all the cost needs
  observed_options_ = run_options_;
  observed_options_.observer = observer;
}

PointResult Evaluator::evaluate(const std::vector<double>& x) const {
  return evaluate_batch({x}).front();
}

std::vector<PointResult> Evaluator::evaluate_batch(const std::vector<std::vector<double>>& xs) const {
  const std::size_t S = scenarios_.size();
  std::vector<ControllerGains<double>> gains;
  gains.reserve(xs.size());
  for (const std::vector<double>& x : xs) gains.push_back(space_.decode(x, spec_.controller.gains));

  std::vector<ScenarioCost> runs(xs.size() * S);
  pool_.run(runs.size(), [&](std::size_t job) {
    const std::size_t p = job / S, s = job % S;
    const sim::Scenario& sc = scenarios_[s];
    const bool faulty = sc.fault.kind != sim::FaultSpec::Kind::kNone;
    const sim::SimulationResult r =
        runs::run_scenario(spec_, gains[p], sc, faulty ? observed_options_ : run_options_);
    runs[job] = scenario_cost(r.metrics, sc.duration, cost_, sc.noise.enabled);
    runs[job].scenario = sc.name;
  });
  simulations_ += static_cast<long>(runs.size());

  std::vector<PointResult> out(xs.size());
  for (std::size_t p = 0; p < xs.size(); ++p) {
    PointResult& r = out[p];
    r.scenarios.assign(runs.begin() + static_cast<long>(p * S), runs.begin() + static_cast<long>((p + 1) * S));
    r.cost = aggregate_cost(r.scenarios, cost_.aggregate);
    r.stable = true;
    for (const ScenarioCost& c : r.scenarios) {
      r.stable = r.stable && !c.diverged;
      r.peak_tilt = std::max(r.peak_tilt, c.max_tilt);
      r.peak_rotor_speed = std::max(r.peak_rotor_speed, c.max_rotor_speed);
    }
  }
  return out;
}

}  // namespace rotorforge::tuning
