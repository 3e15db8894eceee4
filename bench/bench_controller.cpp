// Controller::update, one control sample of Section III (position loop, desired attitude,
// command filters, sliding-mode attitude law (43), mixer), for double and float, replaying
// the states of a recorded paper-I flight. Target: <= 100 ns per call in double; float no
// slower on x86. When the build generates the paper's controller header
// (ROTORFORGE_BENCH_GENERATED_HEADER), the generated Controller is measured the same way.
// Counter allocations_per_call: must be 0.
#include <benchmark/benchmark.h>

#include <vector>

#include "bench/allocation_counter.hpp"
#include "bench/paper_setup.hpp"
#include "bench/recorded_flight.hpp"
#include "runtime/controller.hpp"

#ifdef ROTORFORGE_BENCH_GENERATED_HEADER
#include "bench_paper_double.hpp"
#include "bench_paper_float.hpp"
#endif

namespace rotorforge::bench {
namespace {

template <class T>
struct StateSample {
  T v[kStateSize];
};

template <class T, class Ref>
struct ReplayInputs {
  std::vector<StateSample<T>> x;
  std::vector<Ref> r;
};

// Ref: the runtime's Reference<T> or a generated header's own Reference type.
template <class T, class Ref = Reference<T>>
ReplayInputs<T, Ref> replay_inputs() {
  const FlightSamples& f = paper_flight();
  ReplayInputs<T, Ref> in;
  for (std::size_t k = 0; k < f.state.size(); ++k) {
    StateSample<T> x{};
    for (int i = 0; i < kStateSize; ++i) x.v[i] = static_cast<T>(f.state[k][i]);
    in.x.push_back(x);
    in.r.push_back(reference_cast<Ref>(f.reference[k]));
  }
  return in;
}

// One call per iteration; the flight restarts (reset()) when the samples run out, so the
// filters always see the inputs in the order they were flown.
template <class T, class Ctrl, class Ref>
void replay(benchmark::State& state, Ctrl& ctrl) {
  const ReplayInputs<T, Ref> in = replay_inputs<T, Ref>();
  const std::size_t n = in.x.size();
  std::size_t k = 0;
  const long allocations_before = allocations();
  for (auto _ : state) {
    auto cmd = ctrl.update(in.x[k].v, in.r[k]);
    benchmark::DoNotOptimize(cmd);
    if (++k == n) {
      k = 0;
      ctrl.reset();
    }
  }
  state.counters["allocations_per_call"] =
      static_cast<double>(allocations() - allocations_before) / static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void BM_ControllerUpdate(benchmark::State& state) {
  Controller<T> ctrl(cast_config<T>(paper_controller_config()));
  replay<T, Controller<T>, Reference<T>>(state, ctrl);
}
BENCHMARK(BM_ControllerUpdate<double>)->Name("controller_update/runtime/double");
BENCHMARK(BM_ControllerUpdate<float>)->Name("controller_update/runtime/float");

#ifdef ROTORFORGE_BENCH_GENERATED_HEADER
// The generated Controller: gains and settings baked in, default-constructed.
template <class Ctrl, class Ref, class S>
void BM_GeneratedUpdate(benchmark::State& state) {
  Ctrl ctrl;
  replay<S, Ctrl, Ref>(state, ctrl);
}
BENCHMARK(BM_GeneratedUpdate<bench_paper_double::Controller, bench_paper_double::Reference,
                             bench_paper_double::Scalar>)
    ->Name("controller_update/generated/double");
BENCHMARK(BM_GeneratedUpdate<bench_paper_float::Controller, bench_paper_float::Reference,
                             bench_paper_float::Scalar>)
    ->Name("controller_update/generated/float");
#endif

}  // namespace
}  // namespace rotorforge::bench

BENCHMARK_MAIN();
