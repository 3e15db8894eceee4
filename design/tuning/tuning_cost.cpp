#include "design/tuning/tuning_cost.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "design/common/errors.hpp"

namespace rotorforge::tuning {

CostSettings cost_settings(const spec::TuningSettings& t, const std::string& file) {
  CostSettings s;
  if (t.cost == "ise") s.tracking = TrackingTerm::kIse;
  else if (t.cost == "itae") s.tracking = TrackingTerm::kItae;
  else throw InputError(file, t.line, "tuning.cost", "`" + t.cost + "` is not one of ise|itae");
  if (t.aggregate == "mean") s.aggregate = Aggregate::kMean;
  else if (t.aggregate == "worst") s.aggregate = Aggregate::kWorst;
  else if (t.aggregate == "mean+worst") s.aggregate = Aggregate::kMeanPlusWorst;
  else throw InputError(file, t.line, "tuning.aggregate", "`" + t.aggregate + "` is not one of mean|worst|mean+worst");
  auto nonnegative = [&](double v, const char* key) {
    if (!(v >= 0) || !std::isfinite(v)) throw InputError(file, t.line, key, "must be a finite number >= 0");
    return v;
  };
  s.chattering_weight = nonnegative(t.chattering_weight, "tuning.chattering_weight");
  s.yaw_length = nonnegative(t.yaw_length, "tuning.yaw_length");
  s.saturation_weight = nonnegative(t.saturation_weight, "tuning.saturation_weight");
  s.divergence_penalty = nonnegative(t.divergence_penalty, "tuning.divergence_penalty");
  if (!(t.tilt_limit > 0 && t.tilt_limit < M_PI / 2))
    throw InputError(file, t.line, "tuning.tilt_limit", "must lie in (0, pi/2) rad");
  s.tilt_limit = t.tilt_limit;
  return s;
}

const char* to_string(Aggregate a) noexcept {
  switch (a) {
    case Aggregate::kMean: return "mean";
    case Aggregate::kWorst: return "worst";
    case Aggregate::kMeanPlusWorst: return "mean+worst";
  }
  return "?";
}

const char* to_string(TrackingTerm t) noexcept { return t == TrackingTerm::kIse ? "ise" : "itae"; }

ScenarioCost scenario_cost(const sim::Metrics& m, double duration, const CostSettings& s, bool disturbed) {
  ScenarioCost c;
  c.scenario = m.scenario;
  // A run whose state stopped being finite has no measured peak tilt (NaN): it reached at
  // least the singular attitude, which is what the tilt constraint of the Ipopt stage sees.
  c.max_tilt = std::isfinite(m.max_tilt) ? m.max_tilt : M_PI / 2;
  c.max_rotor_speed = m.max_rotor_speed;
  // Tracking first: the position error, and the yaw error against the target the law was
  // asked to track, in metres of rotor arc (l e_psi). Against the raw reference, an
  // infeasible yaw (Table 1's vehicle has 0.30 rad/s^2 of yaw authority for the 0.25 that
  // sin(0.5 t) needs; the governor asks for a third) would weigh 1 rad RMS against
  // millimetres of position, and the tuner would trade position for yaw it cannot get.
  const double l = s.yaw_length;
  c.tracking = s.tracking == TrackingTerm::kIse ? m.position_ise + l * l * m.yaw_target_ise
                                                : m.position_itae + l * m.yaw_target_itae;
  double tv = 0;
  const double steps = m.window_steps > 0 ? static_cast<double>(m.window_steps) : 1.0;
  for (int i = 0; i < 3; ++i) tv += m.total_variation[i] / (steps * s.authority[i]);
  c.chattering = s.chattering_weight * tv;
  // Under scenario III's noise (0.3 rad/s^2 on yaw against the 0.21 rad/s^2 the rotors give
  // its 45 % heavier J_z) some requests leave the limits whatever the gains; the allocation
  // gives up yaw there, and what counts is tracking and not diverging. The rotor-limit term
  // is the flyability criterion of the noise-free runs (as design's own check is), so a noisy
  // run does not trade its tracking for it.
  c.saturation = disturbed ? 0.0 : s.saturation_weight * m.saturation_fraction_after_transient;
  if (m.max_tilt > s.tilt_limit) {
    const double excess = (m.max_tilt - s.tilt_limit) / (M_PI / 2 - s.tilt_limit);
    c.tilt = s.divergence_penalty * excess * excess;
  }
  c.cost = c.tracking + c.chattering + c.saturation + c.tilt;
  // A run whose numbers are not finite is no flight either (it would poison the mean).
  c.diverged = m.divergence.diverged || !std::isfinite(c.cost);
  if (c.diverged) {
    c.divergence_time = m.divergence.diverged ? m.divergence.time : 0.0;
    c.divergence_reason = m.divergence.diverged ? m.divergence.reason : "non-finite metrics";
    const double lived = duration > 0 ? std::clamp(c.divergence_time / duration, 0.0, 1.0) : 0.0;
    c.cost = s.divergence_penalty * (2.0 - lived);
  }
  return c;
}

namespace {

void pack_cost_text(const std::string& text, std::vector<double>& out) {
  out.push_back(static_cast<double>(text.size()));
  for (const char ch : text) out.push_back(static_cast<double>(static_cast<unsigned char>(ch)));
}

double take_cost_value(const std::vector<double>& in, std::size_t& at) {
  if (at >= in.size()) throw std::runtime_error("packed scenario cost: the values end early");
  return in[at++];
}

std::string take_cost_text(const std::vector<double>& in, std::size_t& at) {
  const double n = take_cost_value(in, at);
  if (!(n >= 0) || n != std::floor(n) || n > static_cast<double>(in.size() - at))
    throw std::runtime_error("packed scenario cost: not a string length");
  std::string text(static_cast<std::size_t>(n), '\0');
  for (char& ch : text) {
    const double b = in[at++];
    if (!(b >= 0 && b <= 255) || b != std::floor(b)) throw std::runtime_error("packed scenario cost: not a byte");
    ch = static_cast<char>(static_cast<unsigned char>(b));
  }
  return text;
}

}  // namespace

void pack_scenario_cost(const ScenarioCost& c, std::vector<double>& out) {
  pack_cost_text(c.scenario, out);
  for (const double v : {c.cost, c.tracking, c.chattering, c.saturation, c.tilt}) out.push_back(v);
  out.push_back(c.diverged ? 1.0 : 0.0);
  out.push_back(c.divergence_time);
  pack_cost_text(c.divergence_reason, out);
  out.push_back(c.max_tilt);
  out.push_back(c.max_rotor_speed);
}

ScenarioCost unpack_scenario_cost(const std::vector<double>& in, std::size_t& at) {
  ScenarioCost c;
  c.scenario = take_cost_text(in, at);
  for (double* v : {&c.cost, &c.tracking, &c.chattering, &c.saturation, &c.tilt}) *v = take_cost_value(in, at);
  const double diverged = take_cost_value(in, at);
  if (diverged != 0.0 && diverged != 1.0) throw std::runtime_error("packed scenario cost: not a flag");
  c.diverged = diverged == 1.0;
  c.divergence_time = take_cost_value(in, at);
  c.divergence_reason = take_cost_text(in, at);
  c.max_tilt = take_cost_value(in, at);
  c.max_rotor_speed = take_cost_value(in, at);
  return c;
}

double aggregate_cost(const std::vector<ScenarioCost>& runs, Aggregate a) {
  if (runs.empty()) return 0.0;
  double sum = 0, worst = -INFINITY;
  for (const ScenarioCost& r : runs) {
    sum += r.cost;
    worst = std::max(worst, r.cost);
  }
  const double mean = sum / static_cast<double>(runs.size());
  switch (a) {
    case Aggregate::kMean: return mean;
    case Aggregate::kWorst: return worst;
    case Aggregate::kMeanPlusWorst: return mean + worst;
  }
  return mean;
}

}  // namespace rotorforge::tuning
