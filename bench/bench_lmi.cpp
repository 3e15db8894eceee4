// The observer design of Section IV with its certificate (observer::design_observer: the
// structural checks, the LMI (51) through the CSDP backend, the Eigen-only certificate):
//   lmi51/<problem>           (51) alone (feasibility)
//   lmi51_min_gain/<problem>  (51) with decay rate 1/s, minimising the bound on ||Y||: the
//                             SDP bench/compare times cvxopt on (observer_problems.hpp)
//   default/<problem>         the built-in default objective: decay-rate bisection inside
//                             the disk and sector pole region, one solve per step
//   lmi51_min_gain/random/<n> on random detectable systems, n = 2 ... 24, fixed seeds
// Counters: solver_calls, and certified (1 when the certificate passed; a failure throws).
#include <benchmark/benchmark.h>

#include <string>

#include "bench/observer_problems.hpp"
#include "design/lmi/design_observer.hpp"

namespace rotorforge::bench {
namespace {

void solve(benchmark::State& state, const observer::ObserverProblem& p) {
  observer::ObserverDesign d;
  for (auto _ : state) {
    d = observer::design_observer(p);
    benchmark::DoNotOptimize(d.P.data());
  }
  state.counters["states"] = static_cast<double>(p.A.rows());
  state.counters["solver_calls"] = d.solver_calls;
  state.counters["certified"] = d.certificate.passed ? 1.0 : 0.0;
}

void register_all() {
  auto add = [](const std::string& name, observer::ObserverProblem p) {
    benchmark::RegisterBenchmark(name.c_str(), [p](benchmark::State& s) { solve(s, p); })
        ->Unit(benchmark::kMillisecond);
  };
  add("lmi51/takeoff", lmi51_only(takeoff_observer()));
  add("lmi51/hover12", lmi51_only(hover_observer()));
  add("lmi51_min_gain/takeoff", lmi51_min_gain(takeoff_observer()));
  add("lmi51_min_gain/hover12", lmi51_min_gain(hover_observer()));
  add("default/takeoff", takeoff_observer());
  add("default/hover12", hover_observer());
  for (int n : random_series_sizes())
    add("lmi51_min_gain/random/" + std::to_string(n), random_observer(n, random_series_seed(n)));
}

}  // namespace
}  // namespace rotorforge::bench

int main(int argc, char** argv) {
  rotorforge::bench::register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
