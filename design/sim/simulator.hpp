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

#include "design/model/motor_lag.hpp"
#include "design/model/plant.hpp"
#include "design/sim/input_fault_metrics.hpp"
#include "design/sim/metrics.hpp"
#include "design/sim/scenario.hpp"
#include "design/sim/sensor_noise.hpp"
#include "design/sim/wind.hpp"
#include "design/sim/trace.hpp"

namespace rotorforge::sim {

struct SimulationOptions {
  double step = 1e-3;            // RK4 step [s]
  double control_period = 1e-3;  // controller sample period [s], a multiple of step
  model::PlantModel plant = model::PlantModel::kDesign;
  std::array<double, 2> window = {5.0, 20.0};
  double divergence_bound = 50.0;  // position error [m] beyond which the run diverged
  double trace_period = 0.01;      // [s]; 0 records no trace
  std::string controller_name;
  // true: the plant receives the squared rotor speeds that the command's U asks for through
  // the nominal mixer, negative ones included (the paper's model (9) has no rotor limits);
  // false: the command's clipped rotor_speed_squared, as a real vehicle would.
  bool ideal_actuators = true;
  // The rotors' physical range [rad/s] when the actuators are not ideal: whatever a
  // controller commands, a rotor turns within it (max infinity: no upper limit).
  double max_rotor_speed = std::numeric_limits<double>::infinity();
  double min_rotor_speed = 0.0;
  double transient = 2.0;  // [s]: saturation after this counts in saturation_fraction_after_transient
  // The rotors' first-order lag T_m [s] (design/model/motor_lag.hpp), with clipped actuators
  // only; 0: the rotors turn at once at what they are given. The rotors start at the first
  // command's speeds (a vehicle that was already flying).
  double motor_time_constant = 0.0;
  // When set (and trace_period > 0), the trace is streamed to this file as it is recorded
  // (Trace::stream_to) instead of held in memory.
  std::string trace_file;
};

struct SimulationResult {
  Metrics metrics;
  Trace trace;
};

// One RK4 step of the plant with the input held (the ZOH of the simulator).
void rk4_step(const model::Plant& plant, const model::PlantInput& in, double h, model::State& x) noexcept;

// Returns a non-empty reason when x is no longer a flight: a non-finite state, a position
// error beyond the bound, or roll/pitch at the singular +-pi/2 of (2b) and (42).
std::string divergence_reason(const model::State& x, const Reference<double>& r, double bound);

namespace detail {
template <class C, class = void>
struct has_fault_estimate : std::false_type {};
template <class C>
struct has_fault_estimate<C, std::void_t<decltype(std::declval<const C&>().fault_estimate())>>
    : std::true_type {};
// Controllers with an all-rotor fault observer: input_fault_estimates() gives f_hat on U1..U3
// and on the vertical acceleration (design/runs/rotor_fault_controller.hpp).
template <class C, class = void>
struct has_input_fault_estimates : std::false_type {};
template <class C>
struct has_input_fault_estimates<C, std::void_t<decltype(std::declval<const C&>().input_fault_estimates())>>
    : std::true_type {};
// Controllers that say which yaw their attitude law tracks (the yaw governor's target).
template <class C, class = void>
struct has_yaw_target : std::false_type {};
template <class C>
struct has_yaw_target<C, std::void_t<decltype(std::declval<const C&>().yaw_target())>> : std::true_type {};
}  // namespace detail

template <class Ctrl>
SimulationResult simulate(const Scenario& sc, const VehicleParams<double>& nominal, Ctrl& ctrl,
                          const SimulationOptions& opt) {
  constexpr bool kFault = detail::has_fault_estimate<Ctrl>::value;
  constexpr bool kInputFault = detail::has_input_fault_estimates<Ctrl>::value;
  const model::Plant plant(sc.plant_params(nominal), opt.plant);
  // A rotor loss switches the plant at its time; the true input faults are what the damaged
  // rotors take from the inputs the intact ones would give, at the same rotor speeds.
  const bool loss = sc.rotor_loss.active();
  const model::Plant damaged(sc.plant_params_after_loss(nominal), opt.plant);
  const Mixer<double> intact_mixer(plant.params(), std::numeric_limits<double>::infinity());
  const Mixer<double> damaged_mixer(damaged.params(), std::numeric_limits<double>::infinity());
  InputFaultAccumulator input_faults(loss ? sc.rotor_loss.time : 0.0);
  double true_input_fault[4] = {0, 0, 0, 0};
  BandLimitedNoise noise(sc.noise);
  const bool windy = sc.wind.enabled(), noisy_sensors = sc.sensor_noise.enabled();
  WindField wind(sc.wind, plant.params());
  SensorNoise sensors(sc.sensor_noise);
  MetricsAccumulator acc(opt.window, sc.fault.step_times());
  acc.set_transient(opt.transient);
  const double w_max = std::isinf(opt.max_rotor_speed) ? opt.max_rotor_speed : opt.max_rotor_speed * opt.max_rotor_speed;
  const double w_min = opt.min_rotor_speed * opt.min_rotor_speed;

  const long steps = std::lround(sc.duration / opt.step);
  const long per_control = std::max(1L, std::lround(opt.control_period / opt.step));
  const long per_trace = opt.trace_period > 0 ? std::max(1L, std::lround(opt.trace_period / opt.step)) : 0;

  std::vector<std::string> extra_columns;
  if (kFault) extra_columns = {"f", "f_hat"};
  if (kInputFault) extra_columns = {"f_1", "f_2", "f_3", "f_4", "f_hat_1", "f_hat_2", "f_hat_3", "f_hat_4"};
  SimulationResult res{Metrics{}, Trace(extra_columns)};
  if (per_trace && !opt.trace_file.empty()) res.trace.stream_to(opt.trace_file);
  else if (per_trace) res.trace.reserve(static_cast<std::size_t>(steps / per_trace + 2));
  res.metrics.scenario = sc.name;
  res.metrics.controller = opt.controller_name;
  res.metrics.plant = model::to_string(opt.plant);

  model::State x = sc.initial_state;
  model::PlantInput in;
  Command<double> cmd{};
  Reference<double> ref{};
  double row[40];
  double requested[4] = {0, 0, 0, 0};
  const double control_dt = per_control * opt.step;
  const Mixer<double> nominal_mixer(nominal, std::numeric_limits<double>::infinity());
  model::MotorLag lag(opt.ideal_actuators ? 0.0 : opt.motor_time_constant, opt.step);
  model::PlantInput lagged;  // what the rotors give over this step (the command, lagged)
  double turning[4] = {0, 0, 0, 0};  // Omega_i^2 the rotors turn at, for the trace

  for (long k = 0;; ++k) {
    const double t = k * opt.step;
    const double f = sc.fault.value(t);
    if (k % per_control == 0) {
      ref = evaluate(sc.reference, t);
      double xa[kStateSize];
      for (int i = 0; i < kStateSize; ++i) xa[i] = x[i];
      if (noisy_sensors) sensors.corrupt(xa);
      cmd = ctrl.update(xa, ref);
      // What the law asked of the rotors, B^-1 U, before any limit (the nominal layout).
      double unused[4];
      nominal_mixer.to_rotor_speeds_squared(cmd.u, requested, unused);
      if (opt.ideal_actuators) {
        for (int i = 0; i < 4; ++i) in.rotor_speed_squared[i] = requested[i];
      } else {
        for (int i = 0; i < 4; ++i) {
          in.rotor_speed_squared[i] = std::min(w_max, std::max(w_min, cmd.rotor_speed_squared[i]));
          if (!(in.rotor_speed_squared[i] == in.rotor_speed_squared[i])) in.rotor_speed_squared[i] = w_min;
        }
      }
      if (k == 0) lag.reset(in.rotor_speed_squared);
      if constexpr (detail::has_yaw_target<Ctrl>::value) acc.on_control_step(t, control_dt, x, ref, cmd, ctrl.yaw_target());
      else acc.on_control_step(t, control_dt, x, ref, cmd);
      if constexpr (kFault) acc.on_fault_sample(t, f, ctrl.fault_estimate());
      if constexpr (kInputFault) {
        for (double& v : true_input_fault) v = 0.0;
        if (loss && t >= sc.rotor_loss.time) {
          double u_intact[4], u_damaged[4];
          intact_mixer.to_inputs(in.rotor_speed_squared, u_intact);
          damaged_mixer.to_inputs(in.rotor_speed_squared, u_damaged);
          for (int i = 0; i < 4; ++i) true_input_fault[i] = u_damaged[i] - u_intact[i];
          true_input_fault[3] *= std::cos(x[kPhi]) * std::cos(x[kTheta]);  // as a vertical acceleration
        }
        input_faults.on_sample(t, true_input_fault, ctrl.input_fault_estimates());
      }
    }
    if (per_trace && k % per_trace == 0) {
      int n = 0;
      row[n++] = t;
      for (double v : x) row[n++] = v;
      row[n++] = ref.position[0];
      row[n++] = ref.position[1];
      row[n++] = ref.position[2];
      row[n++] = ref.yaw;
      for (double u : cmd.u) row[n++] = u;
      for (double w : requested) row[n++] = w;
      if (lag.active()) {
        for (int i = 0; i < 4; ++i) turning[i] = lag.speed()[i] * lag.speed()[i];
      } else {
        for (int i = 0; i < 4; ++i) turning[i] = in.rotor_speed_squared[i];
      }
      for (double w : turning) row[n++] = w;
      if constexpr (kFault) {
        row[n++] = f;
        row[n++] = ctrl.fault_estimate();
      }
      if constexpr (kInputFault) {
        for (double v : true_input_fault) row[n++] = v;
        for (double v : ctrl.input_fault_estimates()) row[n++] = v;
      }
      res.trace.append(row);
    }
    if (k >= steps) break;
    noise.sample(t, in.acceleration_disturbance);
    if (windy) wind.add_acceleration(t, in.acceleration_disturbance);
    in.thrust_fault = f;
    const model::Plant& flying = loss && t >= sc.rotor_loss.time ? damaged : plant;
    if (lag.active()) {
      lagged = in;
      lag.step(in.rotor_speed_squared, lagged.rotor_speed_squared);
      rk4_step(flying, lagged, opt.step, x);
    } else {
      rk4_step(flying, in, opt.step, x);
    }
    // Divergence is detected at the step it happens, with the time and the state. A law whose
    // command the controller had to reject as absurd (kStatusCommandRejected) is no flight
    // either, although the safe command it returned instead keeps the vehicle up.
    std::string why = divergence_reason(x, ref, opt.divergence_bound);
    if (why.empty() && (cmd.status & kStatusCommandRejected) != 0u)
      why = "the controller rejected its own command as absurd (kStatusCommandRejected)";
    if (!why.empty()) {
      Divergence& d = res.metrics.divergence;
      d.diverged = true;
      d.time = t + opt.step;
      d.reason = std::move(why);
      d.state = x;
      break;
    }
  }
  acc.finish(res.metrics, x, ref);
  if constexpr (kInputFault) res.metrics.input_faults = input_faults.finish();
  res.trace.close_stream();
  if (res.metrics.window_steps == 0) {
    char why[200];
    if (res.metrics.divergence.diverged)
      std::snprintf(why, sizeof why, "the run diverged at t = %.4g s, before the window [%.4g, %.4g] s",
                    res.metrics.divergence.time, opt.window[0], opt.window[1]);
    else
      std::snprintf(why, sizeof why, "the window [%.4g, %.4g] s lies outside the run (0 to %.4g s)", opt.window[0],
                    opt.window[1], sc.duration);
    res.metrics.not_measured = why;
  }
  return res;
}

}  // namespace rotorforge::sim
