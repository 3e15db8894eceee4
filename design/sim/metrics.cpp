#include "design/sim/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace rotorforge::sim {

// remainder returns a unchanged within [-pi, pi]; the test spares the call at every sample.
double wrap_angle(double a) noexcept { return std::fabs(a) <= M_PI ? a : std::remainder(a, 2.0 * M_PI); }

MetricsAccumulator::MetricsAccumulator(std::array<double, 2> window, std::vector<double> fault_step_times)
    : window_(window), step_times_(std::move(fault_step_times)) {
  step_sizes_.assign(step_times_.size(), 0.0);
  last_outside_.assign(step_times_.size(), 0.0);
}

void MetricsAccumulator::on_control_step(double t, double dt, const model::State& x,
                                         const Reference<double>& r, const Command<double>& c,
                                         double yaw_target) {
  ++steps_;
  const bool saturated = (c.status & kStatusRotorSaturated) != 0u;
  if (saturated) {
    ++saturated_;
    last_saturation_ = t;
  }
  if (t > transient_ + 1e-9) {
    ++after_steps_;
    if (saturated) ++after_saturated_;
  }
  if (t >= window_[0] - 1e-9 && t <= window_[1] + 1e-9) {
    ++window_steps_;
    if (saturated) ++window_saturated_;
  }
  if (c.status & kStatusAttitudeClamped) ++clamped_;
  if (c.status & kStatusNonFiniteInput) ++nonfinite_;
  if (c.status & kStatusSingularAttitude) ++singular_;
  // std::max would drop a NaN angle and report the last finite tilt as the run's maximum.
  if (!std::isfinite(x[kPhi]) || !std::isfinite(x[kTheta])) state_finite_ = false;
  else max_tilt_ = std::max({max_tilt_, std::fabs(x[kPhi]), std::fabs(x[kTheta])});
  for (double w : c.rotor_speed_squared) {
    max_w2_ = std::max(max_w2_, w);
    min_w2_ = std::min(min_w2_, w);
  }
  // Small tolerance so a window edge on a control instant is included.
  if (t < window_[0] - 1e-9 || t > window_[1] + 1e-9) return;
  const double ep = position_error(x, r);
  const double ey = wrap_angle(r.yaw - x[kPsi]);
  sum_sq_pos_ += ep * ep;
  sum_sq_yaw_ += ey * ey;
  const double eg = std::isnan(yaw_target) ? ey : wrap_angle(yaw_target - x[kPsi]);
  sum_sq_yaw_target_ += eg * eg;
  pos_ise_ += ep * ep * dt;
  yaw_target_ise_ += eg * eg * dt;
  pos_itae_ += t * ep * dt;
  yaw_target_itae_ += t * std::fabs(eg) * dt;
  const double ez = r.position[2] - x[kZ];
  sum_sq_alt_ += ez * ez;
  max_pos_ = std::max(max_pos_, ep);
  ise_ += (ep * ep + ey * ey) * dt;
  itae_ += t * (ep + std::fabs(ey)) * dt;
  ++window_samples_;
  if (have_last_u_)
    for (int i = 0; i < 4; ++i) tv_[i] += std::fabs(c.u[i] - last_u_[i]);
  for (int i = 0; i < 4; ++i) last_u_[i] = c.u[i];
  have_last_u_ = true;
}

void MetricsAccumulator::on_fault_sample(double t, double f, double f_hat) {
  const double e = std::fabs(f - f_hat);
  if (!have_fault_) prev_f_ = f;
  have_fault_ = true;
  last_fault_t_ = t;
  // Settling per step of the fault: the band is 5 % of the step's size; the clock of a
  // step runs until the next step.
  for (std::size_t i = 0; i < step_times_.size(); ++i) {
    const double start = step_times_[i];
    const double end = i + 1 < step_times_.size() ? step_times_[i + 1] : INFINITY;
    if (t < start || t >= end) continue;
    if (step_sizes_[i] == 0.0) {
      // Size of the step: new level minus previous level (from zero at the first step).
      step_sizes_[i] = std::fabs(f - (i == 0 ? 0.0 : prev_f_));
      last_outside_[i] = start;
    }
    if (e > 0.05 * step_sizes_[i]) last_outside_[i] = t;
  }
  prev_f_ = f;
  if (t >= fault_from_) {
    fault_sum_sq_ += e * e;
    fault_max_ = std::max(fault_max_, e);
    ++fault_samples_;
  }
}

void MetricsAccumulator::finish(Metrics& m, const model::State& x, const Reference<double>& r) const {
  m.window = window_;
  const double n = window_samples_ > 0 ? static_cast<double>(window_samples_) : 1.0;
  m.rms_position_error = std::sqrt(sum_sq_pos_ / n);
  m.rms_yaw_error = std::sqrt(sum_sq_yaw_ / n);
  m.rms_yaw_target_error = std::sqrt(sum_sq_yaw_target_ / n);
  m.position_ise = pos_ise_;
  m.yaw_target_ise = yaw_target_ise_;
  m.position_itae = pos_itae_;
  m.yaw_target_itae = yaw_target_itae_;
  m.rms_altitude_error = std::sqrt(sum_sq_alt_ / n);
  m.max_position_error = max_pos_;
  m.integral_squared_error = ise_;
  m.itae = itae_;
  m.total_variation = tv_;
  m.control_steps = steps_;
  m.saturation_fraction = steps_ > 0 ? static_cast<double>(saturated_) / steps_ : 0.0;
  m.clamp_fraction = steps_ > 0 ? static_cast<double>(clamped_) / steps_ : 0.0;
  m.nonfinite_input_fraction = steps_ > 0 ? static_cast<double>(nonfinite_) / steps_ : 0.0;
  m.singular_attitude_fraction = steps_ > 0 ? static_cast<double>(singular_) / steps_ : 0.0;
  m.max_tilt = state_finite_ ? max_tilt_ : NAN;
  m.max_rotor_speed = std::sqrt(max_w2_);
  m.min_rotor_speed = std::isfinite(min_w2_) ? std::sqrt(std::max(0.0, min_w2_)) : 0.0;
  m.saturation_fraction_window = window_steps_ > 0 ? static_cast<double>(window_saturated_) / window_steps_ : NAN;
  m.saturation_fraction_after_transient = after_steps_ > 0 ? static_cast<double>(after_saturated_) / after_steps_ : 0.0;
  m.last_saturation_time = last_saturation_;
  m.window_steps = window_steps_;
  m.final_position_error = position_error(x, r);
  if (window_samples_ == 0) {
    // The run never reached the window (it diverged before): its window errors do not
    // exist, and must not read as perfect tracking (metrics.json writes them as null).
    m.rms_position_error = m.rms_yaw_error = m.rms_yaw_target_error = m.rms_altitude_error = m.max_position_error = NAN;
  }
  m.has_fault_estimate = have_fault_;
  if (have_fault_) {
    m.fault_error_from = fault_from_;
    // No sample from fault_error_from on (a run shorter than that): no error to report, and
    // not a perfect 0 either.
    m.fault_rms_error = fault_samples_ > 0 ? std::sqrt(fault_sum_sq_ / fault_samples_) : NAN;
    m.fault_max_error = fault_samples_ > 0 ? fault_max_ : NAN;
    m.fault_settling_times.clear();
    for (std::size_t i = 0; i < step_times_.size(); ++i) {
      const double end = i + 1 < step_times_.size() ? step_times_[i + 1] : last_fault_t_;
      // Never settled: still outside the band at the end of the step's interval.
      const bool settled = last_outside_[i] < end - 0.05;
      m.fault_settling_times.push_back(settled ? last_outside_[i] - step_times_[i] : NAN);
    }
  }
}

}  // namespace rotorforge::sim
