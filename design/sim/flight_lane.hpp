// One vehicle's run in the closed loop, step by step, without the plant's integration: the
// controller at its sample period (sensing, command, what the rotors are given), the plant's
// input over each step (noise, wind, fault, the rotors' lag) and the divergence check. The
// scalar engine (simulator.hpp) integrates one lane with rk4_step; the batched engine
// (batch_simulator.hpp) integrates many lanes at once, one per SIMD lane. Both run this
// same code for everything else, so a lane's flight is the scalar flight.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>

#include "design/model/motor_lag.hpp"
#include "design/model/plant.hpp"
#include "design/sim/input_fault_metrics.hpp"
#include "design/sim/metrics.hpp"
#include "design/sim/noise.hpp"
#include "design/sim/scenario.hpp"
#include "design/sim/sensor_noise.hpp"
#include "design/sim/simulation_options.hpp"
#include "design/sim/wind.hpp"
#include "runtime/desired_attitude.hpp"

namespace rotorforge::sim {

// Roll or pitch this close to +-pi/2 is the singular attitude of (2b) and (42): a flipped vehicle.
constexpr double kSingularAttitude = M_PI / 2 - 1e-3;

// Whether x is still a flight, and if not why: a non-finite state, a position error beyond the
// bound, or roll/pitch at the singular +-pi/2 of (2b) and (42). The one test of divergence,
// which divergence_reason() puts in words. Decided without building text, as at every step.
struct FlightCheck {
  enum class Kind { kFlying, kNonFinite, kBeyondBound, kSingularAttitude };
  Kind kind = Kind::kFlying;
  int entry = 0;               // kNonFinite: the first non-finite entry of x
  double position_error = 0;   // kBeyondBound: the error [m]
  bool flying() const noexcept { return kind == Kind::kFlying; }
};

inline FlightCheck check_flight(const model::State& x, const Reference<double>& r, double bound) noexcept {
  FlightCheck c;
  for (int i = 0; i < kStateSize; ++i)
    if (!std::isfinite(x[i])) {
      c.kind = FlightCheck::Kind::kNonFinite;
      c.entry = i;
      return c;
    }
  c.position_error = position_error(x, r);
  if (c.position_error > bound) c.kind = FlightCheck::Kind::kBeyondBound;
  // Roll or pitch reaching +-pi/2: W(xi) of (2b) is singular and the vehicle has flipped.
  else if (std::fabs(x[kPhi]) > kSingularAttitude || std::fabs(x[kTheta]) > kSingularAttitude)
    c.kind = FlightCheck::Kind::kSingularAttitude;
  return c;
}

// The reason of a check that is not a flight ("" for a flight).
std::string divergence_reason(const FlightCheck& c, double bound);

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
// Controllers that can share the heading of their step with other lanes (Controller's
// update with a HeadingMemo).
template <class C, class = void>
struct shares_heading : std::false_type {};
template <class C>
struct shares_heading<C, std::void_t<decltype(std::declval<C&>().update(
                             std::declval<const double (&)[kStateSize]>(), std::declval<const Reference<double>&>(),
                             std::declval<HeadingMemo<double>&>()))>> : std::true_type {};
// Controllers that say which yaw their attitude law tracks (the yaw governor's target).
template <class C, class = void>
struct has_yaw_target : std::false_type {};
template <class C>
struct has_yaw_target<C, std::void_t<decltype(std::declval<const C&>().yaw_target())>> : std::true_type {};
}  // namespace detail

template <class Ctrl>
class FlightLane {
 public:
  static constexpr bool kFault = detail::has_fault_estimate<Ctrl>::value;
  static constexpr bool kInputFault = detail::has_input_fault_estimates<Ctrl>::value;

  FlightLane(const Scenario& sc, const VehicleParams<double>& nominal, Ctrl& ctrl, const SimulationOptions& opt)
      : sc_(&sc),
        ctrl_(&ctrl),
        opt_(&opt),
        plant_(sc.plant_params(nominal), opt.plant),
        loss_(sc.rotor_loss.active()),
        damaged_(sc.plant_params_after_loss(nominal), opt.plant),
        intact_mixer_(plant_.params(), std::numeric_limits<double>::infinity()),
        damaged_mixer_(damaged_.params(), std::numeric_limits<double>::infinity()),
        input_faults_(loss_ ? sc.rotor_loss.time : 0.0),
        noise_(sc.noise),
        faulty_(sc.fault.kind != FaultSpec::Kind::kNone),
        noisy_(sc.noise.enabled),
        windy_(sc.wind.enabled()),
        noisy_sensors_(sc.sensor_noise.enabled()),
        wind_(sc.wind, plant_.params()),
        sensors_(sc.sensor_noise),
        acc_(opt.window, sc.fault.step_times()),
        w_max_(std::isinf(opt.max_rotor_speed) ? opt.max_rotor_speed : opt.max_rotor_speed * opt.max_rotor_speed),
        w_min_(opt.min_rotor_speed * opt.min_rotor_speed),
        steps_(std::lround(sc.duration / opt.step)),
        per_control_(std::max(1L, std::lround(opt.control_period / opt.step))),
        nominal_mixer_(nominal, std::numeric_limits<double>::infinity()),
        lag_(opt.ideal_actuators ? 0.0 : opt.motor_time_constant, opt.step),
        x_(sc.initial_state) {
    acc_.set_transient(opt.transient);
    metrics_.scenario = sc.name;
    metrics_.controller = opt.controller_name;
    metrics_.plant = model::to_string(opt.plant);
  }

  long steps() const noexcept { return steps_; }
  const ReferenceSpec& reference_spec() const noexcept { return sc_->reference; }
  // Steps per control update.
  long control_steps() const noexcept { return per_control_; }

  // Step k begins at t = k h: the controller's update when one is due. `shared`, when given,
  // is evaluate(reference_spec(), k h), computed once for lanes that share the reference;
  // `heading`, when given, the heading memo of lanes that fly side by side (the commands are
  // the same without it).
  void control(long k, const Reference<double>* shared = nullptr, HeadingMemo<double>* heading = nullptr) {
    t_ = k * opt_->step;
    // Without a fault, noise or wind their samplers are not called at every step: the values
    // they would give (0) are the ones held.
    f_ = faulty_ ? sc_->fault.value(t_) : 0.0;
    if (k % per_control_ != 0) return;
    ref_ = shared ? *shared : evaluate(sc_->reference, t_);
    double xa[kStateSize];
    for (int i = 0; i < kStateSize; ++i) xa[i] = x_[i];
    if (noisy_sensors_) sensors_.corrupt(xa);
    // Read from the returned command, held in cmd_ at the end: reading cmd_ right after the
    // copy into it stalls on the stores (store forwarding), a measurable share of a step.
    const Command<double> cmd = update_law(xa, heading);
    // What the law asked of the rotors, B^-1 U, before any limit (the nominal layout); the
    // allocation within limits is not needed here (the rotors' limits are applied below).
    nominal_mixer_.request(cmd.u, requested_);
    if (opt_->ideal_actuators) {
      for (int i = 0; i < 4; ++i) in_.rotor_speed_squared[i] = requested_[i];
    } else {
      for (int i = 0; i < 4; ++i) {
        in_.rotor_speed_squared[i] = std::min(w_max_, std::max(w_min_, cmd.rotor_speed_squared[i]));
        if (!(in_.rotor_speed_squared[i] == in_.rotor_speed_squared[i])) in_.rotor_speed_squared[i] = w_min_;
      }
    }
    if (k == 0) lag_.reset(in_.rotor_speed_squared);
    const double control_dt = per_control_ * opt_->step;
    if constexpr (detail::has_yaw_target<Ctrl>::value) acc_.on_control_step(t_, control_dt, x_, ref_, cmd, ctrl_->yaw_target());
    else acc_.on_control_step(t_, control_dt, x_, ref_, cmd);
    cmd_ = cmd;
    if constexpr (kFault) acc_.on_fault_sample(t_, f_, ctrl_->fault_estimate());
    if constexpr (kInputFault) {
      // The true input faults: what the damaged rotors take from the inputs the intact ones
      // would give at the same speeds (the thrust one as a vertical acceleration).
      for (double& v : true_input_fault_) v = 0.0;
      if (loss_ && t_ >= sc_->rotor_loss.time) {
        double u_intact[4], u_damaged[4];
        intact_mixer_.to_inputs(in_.rotor_speed_squared, u_intact);
        damaged_mixer_.to_inputs(in_.rotor_speed_squared, u_damaged);
        for (int i = 0; i < 4; ++i) true_input_fault_[i] = u_damaged[i] - u_intact[i];
        true_input_fault_[3] *= std::cos(x_[kPhi]) * std::cos(x_[kTheta]);
      }
      input_faults_.on_sample(t_, true_input_fault_, ctrl_->input_fault_estimates());
    }
  }

  // What acts on the plant over step k (after control(k), for k < steps()): the held
  // command, noise, wind and fault, and what the lagging rotors give.
  const model::PlantInput& plant_input() {
    if (noisy_) noise_.sample(t_, in_.acceleration_disturbance);
    else if (windy_) for (double& a : in_.acceleration_disturbance) a = 0.0;
    if (windy_) wind_.add_acceleration(t_, in_.acceleration_disturbance);
    in_.thrust_fault = f_;
    if (!lag_.active()) return in_;
    lagged_ = in_;
    lag_.step(in_.rotor_speed_squared, lagged_.rotor_speed_squared);
    return lagged_;
  }

  // After the plant moved the state over the step: true when the run diverged (recorded).
  // Divergence is detected at the step it happens, with the time and the state. A law whose
  // command the controller had to reject as absurd (kStatusCommandRejected) is no flight
  // either, although the safe command it returned instead keeps the vehicle up.
  bool diverged_after_step() {
    // The common case, a flight, is decided without building the reason's text.
    const FlightCheck check = check_flight(x_, ref_, opt_->divergence_bound);
    if (check.flying() && (cmd_.status & kStatusCommandRejected) == 0u) return false;
    std::string why = divergence_reason(check, opt_->divergence_bound);
    if (why.empty() && (cmd_.status & kStatusCommandRejected) != 0u)
      why = "the controller rejected its own command as absurd (kStatusCommandRejected)";
    if (why.empty()) return false;
    Divergence& d = metrics_.divergence;
    d.diverged = true;
    d.time = t_ + opt_->step;
    d.reason = std::move(why);
    d.state = x_;
    return true;
  }

  // Closes the run (after the last step or the divergence).
  Metrics finish() {
    acc_.finish(metrics_, x_, ref_);
    if constexpr (kInputFault) metrics_.input_faults = input_faults_.finish();
    if (metrics_.window_steps == 0) {
      char why[200];
      if (metrics_.divergence.diverged)
        std::snprintf(why, sizeof why, "the run diverged at t = %.4g s, before the window [%.4g, %.4g] s",
                      metrics_.divergence.time, opt_->window[0], opt_->window[1]);
      else
        std::snprintf(why, sizeof why, "the window [%.4g, %.4g] s lies outside the run (0 to %.4g s)",
                      opt_->window[0], opt_->window[1], sc_->duration);
      metrics_.not_measured = why;
    }
    return std::move(metrics_);
  }

  model::State& state() noexcept { return x_; }
  // The plant over the current step: the damaged one from a rotor loss's time on.
  const model::Plant& plant() const noexcept { return loss_ && t_ >= sc_->rotor_loss.time ? damaged_ : plant_; }
  // Whether the plant changes during the run (a rotor loss): the batched engine, which holds
  // each lane's plant parameters, does not fly such a scenario.
  bool plant_changes() const noexcept { return loss_; }
  // For the trace: the step's time, fault, reference, command and rotors.
  double time() const noexcept { return t_; }
  double fault() const noexcept { return f_; }
  double fault_estimate() const { return ctrl_->fault_estimate(); }
  const double (&true_input_fault() const noexcept)[4] { return true_input_fault_; }
  const std::array<double, 4>& input_fault_estimates() const { return ctrl_->input_fault_estimates(); }
  const Reference<double>& reference() const noexcept { return ref_; }
  const Command<double>& command() const noexcept { return cmd_; }
  using Rotors = double[4];
  const Rotors& requested() const noexcept { return requested_; }
  // Omega_i^2 the rotors turn at.
  void turning(double (&w)[4]) const noexcept {
    for (int i = 0; i < 4; ++i) w[i] = lag_.active() ? lag_.speed()[i] * lag_.speed()[i] : in_.rotor_speed_squared[i];
  }

 private:
  Command<double> update_law(const double (&xa)[kStateSize], HeadingMemo<double>* heading) {
    if constexpr (detail::shares_heading<Ctrl>::value)
      if (heading) return ctrl_->update(xa, ref_, *heading);
    return ctrl_->update(xa, ref_);
  }

  const Scenario* sc_;
  Ctrl* ctrl_;
  const SimulationOptions* opt_;
  model::Plant plant_;
  bool loss_;
  model::Plant damaged_;
  Mixer<double> intact_mixer_, damaged_mixer_;
  InputFaultAccumulator input_faults_;
  double true_input_fault_[4] = {0, 0, 0, 0};
  BandLimitedNoise noise_;
  bool faulty_, noisy_, windy_, noisy_sensors_;
  WindField wind_;
  SensorNoise sensors_;
  MetricsAccumulator acc_;
  double w_max_, w_min_;
  long steps_, per_control_;
  Mixer<double> nominal_mixer_;
  model::MotorLag lag_;
  model::State x_;
  model::PlantInput in_, lagged_;  // lagged_: what the rotors give over this step (the command, lagged)
  Command<double> cmd_{};
  Reference<double> ref_{};
  double requested_[4] = {0, 0, 0, 0};
  double t_ = 0, f_ = 0;
  Metrics metrics_;
};

}  // namespace rotorforge::sim
