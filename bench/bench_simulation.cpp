// Closed-loop simulation through the design tool's own path (runs::run_scenario: spec ->
// runtime Controller -> sim::simulate, RK4 at 1 ms, the controller every step, no trace):
//   closed_loop/paper-I          one 20 s flight of scenario I (20 000 controller+RK4 steps)
//   closed_loop_duration/<s>     the same flight lasting 5, 10, 20, 40 and 80 s: the cost
//                                should be linear in the duration (no per-run setup cost
//                                worth the name, no growth per step)
// Counters: steps_per_second (controller+RK4 steps; target >= 3 million on one core), the
// run's RMS position error over [5, 20] s (bench/compare checks its Python port against it),
// and allocations_per_run: the run's setup only, so the same for every duration.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench/allocation_counter.hpp"
#include "bench/paper_setup.hpp"
#include "design/runs/run_scenario.hpp"

namespace rotorforge::bench {
namespace {

void fly(benchmark::State& state, const sim::Scenario& sc) {
  runs::RunOptions opt;
  opt.controller = runs::ControllerKind::kBsmc;
  opt.record_trace = false;
  const spec::Spec& spec = paper_spec();
  const double steps = std::round(sc.duration / spec.simulation.step);
  double rms = 0;
  const long allocations_before = allocations();
  for (auto _ : state) {
    sim::SimulationResult r = runs::run_scenario(spec, sc, opt);
    rms = r.metrics.rms_position_error;
    benchmark::DoNotOptimize(r);
  }
  state.counters["steps_per_second"] =
      benchmark::Counter(steps * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["rms_position_error_m"] = rms;
  state.counters["allocations_per_run"] =
      static_cast<double>(allocations() - allocations_before) / static_cast<double>(state.iterations());
}

void BM_ClosedLoopPaperI(benchmark::State& state) { fly(state, paper_scenario("paper-I")); }
BENCHMARK(BM_ClosedLoopPaperI)->Name("closed_loop/paper-I")->Unit(benchmark::kMillisecond);

void BM_ClosedLoopDuration(benchmark::State& state) {
  sim::Scenario sc = paper_scenario("paper-I");
  sc.duration = static_cast<double>(state.range(0));
  fly(state, sc);
}
BENCHMARK(BM_ClosedLoopDuration)
    ->Name("closed_loop_duration")
    ->Arg(5)->Arg(10)->Arg(20)->Arg(40)->Arg(80)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rotorforge::bench

BENCHMARK_MAIN();
