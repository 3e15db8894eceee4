// Controller::update, one control sample of Section III (position loop, desired attitude,
// command filters, sliding-mode attitude law (43), mixer), for double and float, replaying
// the states of a recorded paper-I flight. Target: <= 100 ns per call in double; float no
// slower on x86. When the build generates the paper's controller header
// (ROTORFORGE_BENCH_GENERATED_HEADER), the generated Controller is measured the same way.
// Counter allocations_per_call: must be 0. controller_update_body_rates replays the same
// flight with the gyro's body rates in the state (update_body_rates, the inverse of (2b) before
// update): target within 10 % of controller_update.
#include <benchmark/benchmark.h>

#include <vector>

#include "bench/allocation_counter.hpp"
#include "bench/paper_setup.hpp"
#include "bench/recorded_flight.hpp"
#include "design/common/config_cast.hpp"
#include "runtime/controller.hpp"
#include "runtime/euler_kinematics.hpp"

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

enum class Rates { kEuler, kBody };

// Ref: the runtime's Reference<T> or a generated header's own Reference type. With
// Rates::kBody the Euler-angle rates of the flight are replaced by the body rates (2b).
template <class T, class Ref = Reference<T>, Rates R = Rates::kEuler>
ReplayInputs<T, Ref> replay_inputs() {
  const FlightSamples& f = paper_flight();
  ReplayInputs<T, Ref> in;
  for (std::size_t k = 0; k < f.state.size(); ++k) {
    StateSample<T> x{};
    for (int i = 0; i < kStateSize; ++i) x.v[i] = static_cast<T>(f.state[k][i]);
    if (R == Rates::kBody) {
      const double rates[3] = {f.state[k][kDPhi], f.state[k][kDTheta], f.state[k][kDPsi]};
      double pqr[3];
      body_rates_from_euler_rates(f.state[k][kPhi], f.state[k][kTheta], rates, pqr);
      x.v[kDPhi] = static_cast<T>(pqr[0]);
      x.v[kDTheta] = static_cast<T>(pqr[1]);
      x.v[kDPsi] = static_cast<T>(pqr[2]);
    }
    in.x.push_back(x);
    in.r.push_back(reference_cast<Ref>(f.reference[k]));
  }
  return in;
}

// One call per iteration; the flight restarts (reset()) when the samples run out, so the
// filters always see the inputs in the order they were flown.
template <class T, class Ctrl, class Ref, Rates R = Rates::kEuler>
void replay(benchmark::State& state, Ctrl& ctrl) {
  const ReplayInputs<T, Ref> in = replay_inputs<T, Ref, R>();
  const std::size_t n = in.x.size();
  std::size_t k = 0;
  const long allocations_before = allocations();
  for (auto _ : state) {
    auto cmd = R == Rates::kEuler ? ctrl.update(in.x[k].v, in.r[k]) : ctrl.update_body_rates(in.x[k].v, in.r[k]);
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
  Controller<T> ctrl(config_cast<T>(paper_controller_config()));
  replay<T, Controller<T>, Reference<T>>(state, ctrl);
}
BENCHMARK(BM_ControllerUpdate<double>)->Name("controller_update/runtime/double");
BENCHMARK(BM_ControllerUpdate<float>)->Name("controller_update/runtime/float");

template <class T>
void BM_ControllerUpdateBodyRates(benchmark::State& state) {
  Controller<T> ctrl(config_cast<T>(paper_controller_config()));
  replay<T, Controller<T>, Reference<T>, Rates::kBody>(state, ctrl);
}
BENCHMARK(BM_ControllerUpdateBodyRates<double>)->Name("controller_update_body_rates/runtime/double");
BENCHMARK(BM_ControllerUpdateBodyRates<float>)->Name("controller_update_body_rates/runtime/float");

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

template <class Ctrl, class Ref, class S>
void BM_GeneratedUpdateBodyRates(benchmark::State& state) {
  Ctrl ctrl;
  replay<S, Ctrl, Ref, Rates::kBody>(state, ctrl);
}
BENCHMARK(BM_GeneratedUpdateBodyRates<bench_paper_double::Controller, bench_paper_double::Reference,
                                      bench_paper_double::Scalar>)
    ->Name("controller_update_body_rates/generated/double");
BENCHMARK(BM_GeneratedUpdateBodyRates<bench_paper_float::Controller, bench_paper_float::Reference,
                                      bench_paper_float::Scalar>)
    ->Name("controller_update_body_rates/generated/float");
#endif

}  // namespace
}  // namespace rotorforge::bench

BENCHMARK_MAIN();
