// One tuning evaluation: the tuner's Evaluator (design/tuning/evaluator.hpp) scoring the
// spec's start gains, i.e. every scenario of the built-in spec's tuning cost (paper-I,
// paper-II, paper-III and tuning.monte_carlo = 2 perturbed draws of III, 20 s each) flown
// and scored. The default tuning spends tuning.budget of these plus Ipopt's; their cost
// sets the tool's wall time. On 1 thread and on 2 (the pool the tuner uses).
#include <benchmark/benchmark.h>

#include "bench/paper_setup.hpp"
#include "design/tuning/evaluator.hpp"
#include "design/tuning/scenario_set.hpp"
#include "design/tuning/tuner.hpp"

namespace rotorforge::bench {
namespace {

void BM_TuningEvaluation(benchmark::State& state) {
  const spec::Spec& spec = paper_spec();
  const spec::TuningSettings& t = spec.tuning;
  const tuning::DecisionSpace space(t, spec.file);
  const tuning::CostSettings cost = tuning::cost_settings(t, spec.file);
  const std::vector<sim::Scenario> scenarios = tuning::tuning_scenarios(spec);
  const runs::ControllerKind kind = tuning::controller_for(space, spec.file, t.line);
  tuning::ThreadPool pool(static_cast<int>(state.range(0)));
  const tuning::Evaluator ev(spec, scenarios, space, cost, kind, pool);
  const std::vector<double> x0 = space.encode(spec.controller.gains);
  double cost_value = 0;
  for (auto _ : state) {
    tuning::PointResult r = ev.evaluate(x0);
    benchmark::DoNotOptimize(r);
    cost_value = r.cost;
  }
  state.counters["scenarios"] = static_cast<double>(scenarios.size());
  state.counters["cost"] = cost_value;
}
BENCHMARK(BM_TuningEvaluation)
    ->Name("tuning_evaluation/threads")
    ->Arg(1)->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace rotorforge::bench

BENCHMARK_MAIN();
