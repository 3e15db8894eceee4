// What a run tells about a controller: tracking errors over a window (default [5, 20] s),
// chattering (total variation of each U), physical realizability (saturation_fraction),
// divergence (when, why, in what state), and fault-estimation errors when an observer runs.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "design/model/plant.hpp"
#include "design/sim/input_fault_metrics.hpp"
#include "runtime/types.hpp"

namespace rotorforge::sim {

struct Divergence {
  bool diverged = false;
  double time = 0.0;
  std::string reason;
  model::State state{};
};

struct Metrics {
  std::string scenario;
  std::string controller;
  std::string plant;
  std::array<double, 2> window = {5.0, 20.0};
  double rms_position_error = 0.0;
  double max_position_error = 0.0;
  double rms_yaw_error = 0.0;             // of the reference yaw minus yaw, over the window [rad]
  // Of the yaw target the attitude law tracks (the yaw governor's psi_g, yaw_governor.hpp;
  // the reference itself without a governor) minus yaw: what the gains can change. The
  // governor's departure from an infeasible yaw reference is the vehicle's, not the gains'.
  double rms_yaw_target_error = 0.0;
  double position_ise = 0.0;               // int over the window of |e_p|^2 dt [m^2 s]
  double yaw_target_ise = 0.0;             // int over the window of (psi_g - psi)^2 dt [rad^2 s]
  double position_itae = 0.0;              // int of t |e_p| dt [m s^2]
  double yaw_target_itae = 0.0;            // int of t |psi_g - psi| dt [rad s^2]
  double final_position_error = 0.0;
  double integral_squared_error = 0.0;  // int (|e_p|^2 + e_psi^2) dt over the window
  double itae = 0.0;                     // int t (|e_p| + |e_psi|) dt over the window
  std::array<double, 4> total_variation = {0, 0, 0, 0};  // sum |U_k - U_{k-1}| in the window
  double saturation_fraction = 0.0;      // control steps whose requested Omega^2 left [Omega_min^2, Omega_max^2]
  double saturation_fraction_window = 0.0;  // the same, over the steps in the window
  double saturation_fraction_after_transient = 0.0;  // the same, over the steps after the start-up transient
  double last_saturation_time = NAN;     // [s], the last step whose request left the limits (NaN: none)
  double clamp_fraction = 0.0;           // control steps with the desired attitude clamped
  double nonfinite_input_fraction = 0.0; // control steps the controller refused (kStatusNonFiniteInput)
  double singular_attitude_fraction = 0.0;  // control steps near |phi|, |theta| = pi/2 (kStatusSingularAttitude)
  double max_tilt = 0.0;                 // max over the run of max(|phi|, |theta|) [rad]; NaN once the state was not finite
  double max_rotor_speed = 0.0;          // [rad/s], of the commanded (applied) speeds
  double min_rotor_speed = 0.0;          // [rad/s], likewise
  long control_steps = 0;
  long window_steps = 0;                 // control steps inside the window
  // Why the window errors were not measured (no control step inside the window: the window
  // lies outside the run, or the run diverged before it); "" when they were. Tables print
  // "not measured" and metrics.json gives the reason, never NaN.
  std::string not_measured;
  Divergence divergence;
  // Fault estimation (present when has_fault_estimate).
  bool has_fault_estimate = false;
  double fault_rms_error = 0.0;  // of f - f_hat over t >= fault_error_from; NaN without samples there
  double fault_max_error = 0.0;  // likewise
  double fault_error_from = 10.0;
  std::vector<double> fault_settling_times;  // per fault step; NaN when it never settles
  double rms_altitude_error = 0.0;           // over the window, for take-off comparisons
  InputFaultMetrics input_faults;            // with the all-rotor fault observer
};

// Accumulates Metrics at the control instants of a run.
class MetricsAccumulator {
 public:
  MetricsAccumulator(std::array<double, 2> window, std::vector<double> fault_step_times);
  // yaw_target: the yaw the attitude law was asked to track at t (NaN: the reference yaw).
  void on_control_step(double t, double dt, const model::State& x, const Reference<double>& r,
                       const Command<double>& c, double yaw_target = NAN);
  void on_fault_sample(double t, double f, double f_hat);
  // Saturation after this time [s] counts as after the start-up transient.
  void set_transient(double t) noexcept { transient_ = t; }
  // Closes the run: the final state and reference give final_position_error.
  void finish(Metrics& m, const model::State& x, const Reference<double>& r) const;

 private:
  std::array<double, 2> window_;
  double sum_sq_pos_ = 0, sum_sq_yaw_ = 0, sum_sq_yaw_target_ = 0, pos_ise_ = 0, yaw_target_ise_ = 0,
         pos_itae_ = 0, yaw_target_itae_ = 0, sum_sq_alt_ = 0, max_pos_ = 0, ise_ = 0, itae_ = 0;
  long window_samples_ = 0, steps_ = 0, saturated_ = 0, clamped_ = 0, nonfinite_ = 0, singular_ = 0;
  bool state_finite_ = true;
  std::array<double, 4> tv_ = {0, 0, 0, 0};
  std::array<double, 4> last_u_ = {0, 0, 0, 0};
  bool have_last_u_ = false;
  double max_tilt_ = 0, max_w2_ = 0, min_w2_ = INFINITY;
  double transient_ = 2.0, last_saturation_ = NAN;
  long window_steps_ = 0, window_saturated_ = 0, after_steps_ = 0, after_saturated_ = 0;
  // fault
  std::vector<double> step_times_;
  std::vector<double> step_sizes_;
  std::vector<double> last_outside_;  // last time |f - f_hat| was outside the band, per step
  double fault_sum_sq_ = 0, fault_max_ = 0, fault_from_ = 10.0, prev_f_ = 0, last_fault_t_ = 0;
  long fault_samples_ = 0;
  bool have_fault_ = false;
};

// |p_r - p| [m]. Inline: the divergence check (flight_lane.hpp) asks for it at every step.
inline double position_error(const model::State& x, const Reference<double>& r) noexcept {
  const double ex = r.position[0] - x[kX], ey = r.position[1] - x[kY], ez = r.position[2] - x[kZ];
  return std::sqrt(ex * ex + ey * ey + ez * ez);
}
double wrap_angle(double a) noexcept;

}  // namespace rotorforge::sim
