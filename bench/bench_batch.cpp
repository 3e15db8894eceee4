// The batched engine (design/sim/batch_simulator.hpp, sim::kBatchLanes draws per SIMD batch)
// against the scalar closed loop (sim::simulate, one draw at a time), on the same draws, in
// one program so that their ratio is measured under the same load:
//   closed_loop_scalar/nominal, closed_loop_batch/nominal
//       the built-in design (its law with clipped rotors) flying paper-I for 20 s on the
//       nominal vehicle, kBatchLanes times: bench_simulation's closed_loop/paper-I, the
//       scalar closed loop the batched engine is to beat;
//   closed_loop_scalar/design, closed_loop_batch/design
//       the same flight as its campaign draws it: draws 0..kBatchLanes-1 of its verification
//       block (mass, inertia, drag, motor lag up to 20 ms, sensor noise, start), seed 1;
//   closed_loop_scalar/paper-original, closed_loop_batch/paper-original
//       examples/paper-original.yaml (the paper's law, ideal actuators) flying paper-I for
//       20 s with the plant's inertia scaled per axis as bench/compare/numpy_batch_sim.py
//       scales it: the C++ side of the numpy comparison.
// Counter vehicle_steps_per_second: controller updates + RK4 steps of one vehicle, per
// second of the benchmark thread's CPU (one core).
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "bench/paper_setup.hpp"
#include "design/runs/run_batch.hpp"
#include "design/verify/draw_parameters.hpp"

namespace rotorforge::bench {
namespace {

struct Lanes {
  const spec::Spec* spec;
  std::vector<sim::Scenario> scenarios;
  std::vector<runs::RunOptions> options;
  double steps = 0;  // per lane
};

runs::RunOptions no_trace() {
  runs::RunOptions o;
  o.record_trace = false;
  return o;
}

const Lanes& design_lanes() {
  static const Lanes lanes = [] {
    Lanes l{&paper_spec(), {}, {}, 0};
    const spec::Spec& s = paper_spec();
    const sim::Scenario& base = paper_scenario("paper-I");
    for (int k = 0; k < sim::kBatchLanes; ++k) {
      const auto draw = static_cast<std::uint64_t>(k);
      const verify::DrawParameters p = verify::sample_parameters(s.verification, 1, draw);
      l.scenarios.push_back(verify::perturbed_scenario(base, p, s.verification, 1, draw, 0));
      runs::RunOptions o = no_trace();
      o.motor_time_constant = p.motor_time_constant;
      l.options.push_back(o);
    }
    l.steps = std::round(base.duration / s.simulation.step);
    return l;
  }();
  return lanes;
}

const Lanes& nominal_lanes() {
  static const Lanes lanes = [] {
    Lanes l{&paper_spec(), {}, {}, 0};
    for (int k = 0; k < sim::kBatchLanes; ++k) {
      l.scenarios.push_back(paper_scenario("paper-I"));
      l.options.push_back(no_trace());
    }
    l.steps = std::round(paper_scenario("paper-I").duration / paper_spec().simulation.step);
    return l;
  }();
  return lanes;
}

const Lanes& paper_original_lanes() {
  static const spec::Spec spec = spec::load_spec(ROTORFORGE_SOURCE_DIR "/examples/paper-original.yaml");
  static const Lanes lanes = [] {
    Lanes l{&spec, {}, {}, 0};
    const sim::Scenario& base = *sim::find_scenario(spec.scenarios, "paper-I");
    for (int k = 0; k < sim::kBatchLanes; ++k) {
      sim::Scenario sc = base;
      // Spread over [0.75, 1.45] per axis, as the numpy batch's draws are.
      for (int i = 0; i < 3; ++i) sc.inertia_scale[i] = 0.75 + 0.7 * std::fmod(0.37 * (k + 1) * (i + 2), 1.0);
      l.scenarios.push_back(sc);
      l.options.push_back(no_trace());
    }
    l.steps = std::round(base.duration / spec.simulation.step);
    return l;
  }();
  return lanes;
}

void report(benchmark::State& state, const Lanes& l) {
  state.counters["vehicle_steps_per_second"] = benchmark::Counter(
      l.steps * static_cast<double>(l.scenarios.size()) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}

void scalar(benchmark::State& state, const Lanes& l) {
  for (auto _ : state)
    for (std::size_t i = 0; i < l.scenarios.size(); ++i) {
      sim::SimulationResult r = runs::run_scenario(*l.spec, l.scenarios[i], l.options[i]);
      benchmark::DoNotOptimize(r);
    }
  report(state, l);
}

void batch(benchmark::State& state, const Lanes& l) {
  for (auto _ : state) {
    std::vector<sim::Metrics> m = runs::run_scenario_batch(*l.spec, l.scenarios, l.options);
    benchmark::DoNotOptimize(m);
  }
  report(state, l);
}

void BM_ScalarNominal(benchmark::State& s) { scalar(s, nominal_lanes()); }
void BM_BatchNominal(benchmark::State& s) { batch(s, nominal_lanes()); }
void BM_ScalarDesign(benchmark::State& s) { scalar(s, design_lanes()); }
void BM_BatchDesign(benchmark::State& s) { batch(s, design_lanes()); }
void BM_ScalarPaperOriginal(benchmark::State& s) { scalar(s, paper_original_lanes()); }
void BM_BatchPaperOriginal(benchmark::State& s) { batch(s, paper_original_lanes()); }
BENCHMARK(BM_ScalarNominal)->Name("closed_loop_scalar/nominal")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BatchNominal)->Name("closed_loop_batch/nominal")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScalarDesign)->Name("closed_loop_scalar/design")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BatchDesign)->Name("closed_loop_batch/design")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScalarPaperOriginal)->Name("closed_loop_scalar/paper-original")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BatchPaperOriginal)->Name("closed_loop_batch/paper-original")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rotorforge::bench

BENCHMARK_MAIN();
