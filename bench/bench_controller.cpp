// Controller::update, one control sample of Section III (position loop, desired attitude,
// command filters, sliding-mode attitude law (43), mixer), for double and float, replaying
// the states of a recorded paper-I flight. Target: <= 100 ns per call in double; float no
// slower on x86. When the build generates the paper's controller header
// (ROTORFORGE_BENCH_GENERATED_HEADER), the generated Controller is measured the same way.
#include <benchmark/benchmark.h>

#include <vector>

#include "bench/paper_setup.hpp"
#include "bench/recorded_flight.hpp"
#include "runtime/controller.hpp"

namespace rotorforge::bench {
namespace {

template <class T>
struct StateSample {
  T v[kStateSize];
};

template <class T>
struct ReplayInputs {
  std::vector<StateSample<T>> x;
  std::vector<Reference<T>> r;
};

template <class T>
ReplayInputs<T> replay_inputs() {
  const FlightSamples& f = paper_flight();
  ReplayInputs<T> in;
  for (std::size_t k = 0; k < f.state.size(); ++k) {
    StateSample<T> x{};
    for (int i = 0; i < kStateSize; ++i) x.v[i] = static_cast<T>(f.state[k][i]);
    const Reference<double>& d = f.reference[k];
    Reference<T> r{};
    for (int j = 0; j < 3; ++j) {
      r.position[j] = static_cast<T>(d.position[j]);
      r.velocity[j] = static_cast<T>(d.velocity[j]);
      r.acceleration[j] = static_cast<T>(d.acceleration[j]);
    }
    r.yaw = static_cast<T>(d.yaw);
    r.yaw_rate = static_cast<T>(d.yaw_rate);
    r.yaw_acceleration = static_cast<T>(d.yaw_acceleration);
    in.x.push_back(x);
    in.r.push_back(r);
  }
  return in;
}

// One call per iteration; the flight restarts (reset()) when the samples run out, so the
// filters always see the inputs in the order they were flown.
template <class T>
void BM_ControllerUpdate(benchmark::State& state) {
  const ReplayInputs<T> in = replay_inputs<T>();
  Controller<T> ctrl(cast_config<T>(paper_controller_config()));
  const std::size_t n = in.x.size();
  std::size_t k = 0;
  for (auto _ : state) {
    Command<T> cmd = ctrl.update(in.x[k].v, in.r[k]);
    benchmark::DoNotOptimize(cmd);
    if (++k == n) {
      k = 0;
      ctrl.reset();
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ControllerUpdate<double>)->Name("controller_update/runtime/double");
BENCHMARK(BM_ControllerUpdate<float>)->Name("controller_update/runtime/float");

}  // namespace
}  // namespace rotorforge::bench

BENCHMARK_MAIN();
