// The batched engine: up to kBatchLanes runs of one scenario (each with its own perturbed
// scenario, controller and options) flown together, their plants integrated in one SIMD RK4
// step per time step (batch_plant.hpp) and everything else run per lane by the scalar
// engine's own code (flight_lane.hpp): the runtime control law, sensing, noise, wind, fault,
// rotor limits and lag, metrics. A lane that diverges stops there (its status is its
// Metrics::divergence); the others fly on. No trace: a run to look at replays alone through
// simulate(), which gives the same numbers (tests/sim/batch_simulator_test.cpp).
#pragma once

#include <array>
#include <optional>
#include <stdexcept>
#include <vector>

#include "design/sim/batch_plant.hpp"
#include "design/sim/flight_lane.hpp"
#include "design/sim/simulation_options.hpp"

namespace rotorforge::sim {

// One lane's run: its scenario, controller and options (they must outlive the call).
template <class Ctrl>
struct BatchRun {
  const Scenario* scenario = nullptr;
  Ctrl* controller = nullptr;
  const SimulationOptions* options = nullptr;
};

// Flies runs.size() <= kBatchLanes runs; the metrics in the order of runs. All runs take the
// same time step, number of steps and plant model (one time loop); std::invalid_argument
// otherwise.
template <class Ctrl>
std::vector<Metrics> simulate_batch(const std::vector<BatchRun<Ctrl>>& runs, const VehicleParams<double>& nominal) {
  const int n = static_cast<int>(runs.size());
  if (n == 0) return {};
  if (n > kBatchLanes) throw std::invalid_argument("simulate_batch: more runs than lanes");
  std::array<std::optional<FlightLane<Ctrl>>, kBatchLanes> lanes;
  std::array<const model::Plant*, kBatchLanes> plants{};
  for (int l = 0; l < n; ++l) {
    const BatchRun<Ctrl>& r = runs[l];
    lanes[l].emplace(*r.scenario, nominal, *r.controller, *r.options);
    plants[l] = &lanes[l]->plant();
  }
  const double h = runs[0].options->step;
  const long steps = lanes[0]->steps();
  for (int l = 1; l < n; ++l)
    if (runs[l].options->step != h || lanes[l]->steps() != steps)
      throw std::invalid_argument("simulate_batch: runs of different steps or durations");
  const BatchPlant plant(plants);  // throws for different plant models

  // Per-lane status: flying lanes have a state to move; a diverged lane drops out.
  std::array<model::State*, kBatchLanes> flying{};
  std::array<const model::PlantInput*, kBatchLanes> in{};
  for (int l = 0; l < n; ++l) flying[l] = &lanes[l]->state();
  int left = n;
  // Lanes of one mission (a campaign's draws, a tuning's Monte Carlo cases) share the
  // reference: it is evaluated once per control step for all of them (evaluate() is a pure
  // function of the spec and t, so each lane gets the numbers it would compute itself).
  bool shared = true;
  for (int l = 1; l < n; ++l)
    shared = shared && lanes[l]->control_steps() == lanes[0]->control_steps() &&
             same_reference(lanes[l]->reference_spec(), lanes[0]->reference_spec());
  const long per_control = lanes[0]->control_steps();
  Reference<double> ref{};
  // Laws that invert (41) with the reference yaw (the paper's Remark 3.1) do so with the same
  // yaw in every lane of one mission: its cosine and sine are computed by the first lane and
  // read by the others (Controller::update; with the measured yaw each lane has its own).
  HeadingMemo<double> heading{};
  for (long k = 0; left > 0; ++k) {
    const bool share = shared && k % per_control == 0;
    if (share) ref = evaluate(lanes[0]->reference_spec(), static_cast<double>(k) * h);
    for (int l = 0; l < n; ++l)
      if (flying[l]) lanes[l]->control(k, share ? &ref : nullptr, &heading);
    if (k >= steps) break;
    for (int l = 0; l < n; ++l)
      if (flying[l]) in[l] = &lanes[l]->plant_input();
    plant.step(in, h, flying);
    for (int l = 0; l < n; ++l)
      if (flying[l] && lanes[l]->diverged_after_step()) {
        flying[l] = nullptr;
        --left;
      }
  }
  std::vector<Metrics> out;
  out.reserve(static_cast<std::size_t>(n));
  for (int l = 0; l < n; ++l) out.push_back(lanes[l]->finish());
  return out;
}

}  // namespace rotorforge::sim
