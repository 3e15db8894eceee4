// One RK4 step of the plant (design/sim/simulator.hpp, rk4_step) with the input held: the
// design model (9) with ERRATA items 1-5, and the exact rigid body of (2b) and (4). States
// and rotor speeds replay a recorded paper-I flight; counter allocations_per_call (must be 0).
#include <benchmark/benchmark.h>

#include "bench/allocation_counter.hpp"
#include "bench/paper_setup.hpp"
#include "bench/recorded_flight.hpp"
#include "design/sim/simulator.hpp"

namespace rotorforge::bench {
namespace {

void BM_Rk4Step(benchmark::State& state, model::PlantModel which) {
  const FlightSamples& f = paper_flight();
  const model::Plant plant(paper_spec().vehicle, which);
  const double h = paper_spec().simulation.step;
  const std::size_t n = f.state.size();
  std::size_t k = 0;
  model::PlantInput in;
  const long allocations_before = allocations();
  for (auto _ : state) {
    model::State x = f.state[k];
    for (int i = 0; i < 4; ++i) in.rotor_speed_squared[i] = f.rotor_speed_squared[k][i];
    sim::rk4_step(plant, in, h, x);
    benchmark::DoNotOptimize(x);
    if (++k == n) k = 0;
  }
  state.counters["allocations_per_call"] =
      static_cast<double>(allocations() - allocations_before) / static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_Rk4Step, design, model::PlantModel::kDesign)->Name("rk4_step/design");
BENCHMARK_CAPTURE(BM_Rk4Step, rigid_body, model::PlantModel::kRigidBody)->Name("rk4_step/rigid_body");

}  // namespace
}  // namespace rotorforge::bench

BENCHMARK_MAIN();
