// The closed-loop simulator: fixed-step RK4 of the plant (default step 1 ms), the
// controller called at its own sample period with the command held in between (zero-order
// hold), deterministic for a given seed. Templated on the controller so the hot loop has
// no virtual call; any type with
//     Command<double> update(const double (&x)[12], const Reference<double>& r)
// flies: the runtime Controller, a generated header's Controller, or an input replay.
// A controller that also has `double fault_estimate() const` (its observer's estimate of
// the thrust fault, computed from what it measures) gets `f, f_hat` trace columns and the
// fault-estimation metrics.
#pragma once

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>

#include "design/model/plant.hpp"
#include "design/sim/flight_lane.hpp"
#include "design/sim/metrics.hpp"
#include "design/sim/scenario.hpp"
#include "design/sim/simulation_options.hpp"
#include "design/sim/sensor_noise.hpp"
#include "design/sim/wind.hpp"
#include "design/sim/trace.hpp"

namespace rotorforge::sim {

struct SimulationResult {
  Metrics metrics;
  Trace trace;
};

// One RK4 step of the plant with the input held (the ZOH of the simulator).
void rk4_step(const model::Plant& plant, const model::PlantInput& in, double h, model::State& x) noexcept;

template <class Ctrl>
SimulationResult simulate(const Scenario& sc, const VehicleParams<double>& nominal, Ctrl& ctrl,
                          const SimulationOptions& opt) {
  FlightLane<Ctrl> lane(sc, nominal, ctrl, opt);
  constexpr bool kFault = FlightLane<Ctrl>::kFault;
  constexpr bool kInputFault = FlightLane<Ctrl>::kInputFault;
  const long steps = lane.steps();
  const long per_trace = opt.trace_period > 0 ? std::max(1L, std::lround(opt.trace_period / opt.step)) : 0;

  std::vector<std::string> extra_columns;
  if (kFault) extra_columns = {"f", "f_hat"};
  if (kInputFault) extra_columns = {"f_1", "f_2", "f_3", "f_4", "f_hat_1", "f_hat_2", "f_hat_3", "f_hat_4"};
  SimulationResult res{Metrics{}, Trace(extra_columns)};
  if (per_trace && !opt.trace_file.empty()) res.trace.stream_to(opt.trace_file);
  else if (per_trace) res.trace.reserve(static_cast<std::size_t>(steps / per_trace + 2));

  double row[40];
  model::State& x = lane.state();
  for (long k = 0;; ++k) {
    lane.control(k);
    if (per_trace && k % per_trace == 0) {
      int n = 0;
      row[n++] = lane.time();
      for (double v : x) row[n++] = v;
      const Reference<double>& ref = lane.reference();
      row[n++] = ref.position[0];
      row[n++] = ref.position[1];
      row[n++] = ref.position[2];
      row[n++] = ref.yaw;
      for (double u : lane.command().u) row[n++] = u;
      for (double w : lane.requested()) row[n++] = w;
      double turning[4];
      lane.turning(turning);
      for (double w : turning) row[n++] = w;
      if constexpr (kFault) {
        row[n++] = lane.fault();
        row[n++] = lane.fault_estimate();
      }
      if constexpr (kInputFault) {
        for (double v : lane.true_input_fault()) row[n++] = v;
        for (double v : lane.input_fault_estimates()) row[n++] = v;
      }
      res.trace.append(row);
    }
    if (k >= steps) break;
    rk4_step(lane.plant(), lane.plant_input(), opt.step, x);
    if (lane.diverged_after_step()) break;
  }
  res.metrics = lane.finish();
  res.trace.close_stream();
  return res;
}

}  // namespace rotorforge::sim
