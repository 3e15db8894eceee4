#include "design/verify/campaign.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

#include "design/runs/run_batch.hpp"
#include "design/tuning/thread_pool.hpp"

namespace rotorforge::verify {

const std::array<const char*, ScenarioOutcome::kSize>& ScenarioOutcome::names() {
  static const std::array<const char*, kSize> n = {"rms_position_error", "max_position_error", "final_position_error",
                                                   "saturation_after_transient", "max_tilt", "max_rotor_speed",
                                                   "diverged", "divergence_time"};
  return n;
}

std::string failure_text(unsigned bits) {
  std::string s;
  const std::pair<unsigned, const char*> names[] = {
      {kFailDiverged, "diverged"}, {kFailRms, "rms"}, {kFailMaxError, "max"}, {kFailSaturation, "saturation"}};
  for (const auto& [bit, name] : names)
    if (bits & bit) s += (s.empty() ? "" : "|") + std::string(name);
  return s;
}

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

double DrawResult::worst_rms() const noexcept {
  double w = 0;
  for (const ScenarioOutcome& o : scenarios) w = std::max(w, o.diverged ? kInf : o.rms_position_error);
  return w;
}
double DrawResult::worst_max_error() const noexcept {
  double w = 0;
  for (const ScenarioOutcome& o : scenarios) w = std::max(w, o.diverged ? kInf : o.max_position_error);
  return w;
}
double DrawResult::worst_saturation() const noexcept {
  double w = 0;
  for (const ScenarioOutcome& o : scenarios) w = std::max(w, o.saturation_after_transient);
  return w;
}

std::size_t DrawResult::flat_size(std::size_t scenario_count) noexcept {
  return 2 + DrawParameters::kSize + scenario_count * ScenarioOutcome::kSize;
}

void DrawResult::flatten(double* out) const noexcept {
  *out++ = static_cast<double>(index);
  *out++ = static_cast<double>(failures);
  for (double v : parameters.to_array()) *out++ = v;
  for (const ScenarioOutcome& o : scenarios) {
    *out++ = o.rms_position_error;
    *out++ = o.max_position_error;
    *out++ = o.final_position_error;
    *out++ = o.saturation_after_transient;
    *out++ = o.max_tilt;
    *out++ = o.max_rotor_speed;
    *out++ = o.diverged ? 1.0 : 0.0;
    *out++ = o.divergence_time;
  }
}

DrawResult DrawResult::unflatten(const double* in, std::size_t scenario_count) {
  DrawResult r;
  r.index = static_cast<long>(in[0]);
  r.failures = static_cast<unsigned>(in[1]);
  r.parameters = DrawParameters::from_array(in + 2);
  const double* p = in + 2 + DrawParameters::kSize;
  for (std::size_t i = 0; i < scenario_count; ++i, p += ScenarioOutcome::kSize) {
    ScenarioOutcome o;
    o.rms_position_error = p[0];
    o.max_position_error = p[1];
    o.final_position_error = p[2];
    o.saturation_after_transient = p[3];
    o.max_tilt = p[4];
    o.max_rotor_speed = p[5];
    o.diverged = p[6] != 0.0;
    o.divergence_time = p[7];
    r.scenarios.push_back(o);
  }
  return r;
}

ScenarioOutcome outcome_of(const sim::Metrics& m) noexcept {
  ScenarioOutcome o;
  o.rms_position_error = m.rms_position_error;
  o.max_position_error = m.max_position_error;
  o.final_position_error = m.final_position_error;
  o.saturation_after_transient = m.saturation_fraction_after_transient;
  o.max_tilt = m.max_tilt;
  o.max_rotor_speed = m.max_rotor_speed;
  o.diverged = m.divergence.diverged;
  o.divergence_time = m.divergence.diverged ? m.divergence.time : 0.0;
  return o;
}

unsigned judge(const ScenarioOutcome& o, const spec::VerificationSettings& v) noexcept {
  if (o.diverged) return kFailDiverged;
  unsigned f = 0;
  // Negated comparisons: a NaN metric fails.
  if (!(o.rms_position_error <= v.max_rms_position_error)) f |= kFailRms;
  if (!(o.max_position_error <= v.max_position_error)) f |= kFailMaxError;
  if (!(o.saturation_after_transient <= v.max_saturation_after_transient)) f |= kFailSaturation;
  return f;
}

namespace {

// How draw `draw` flies scenario i of the campaign: its perturbed scenario and options.
sim::Scenario draw_scenario(const CampaignSetup& setup, const DrawParameters& p, std::uint64_t draw, std::size_t i,
                            runs::RunOptions& ro) {
  const spec::Spec& s = *setup.spec;
  const sim::Scenario& base = runs::scenario_by_name(s, s.verification.scenarios[i]);
  sim::Scenario sc = perturbed_scenario(base, p, s.verification, setup.seed, draw, i);
  ro.controller = runs::ControllerKind::kBsmc;
  ro.plant = setup.plant;
  ro.record_trace = false;
  ro.observer = sc.fault.kind != sim::FaultSpec::Kind::kNone ? setup.observer : nullptr;
  ro.rotor_observer = setup.rotor_observer;
  // The draw's lag replaces the plant's own; the loader made it the plant's own when the
  // campaign draws none, so a value of 0 here means rotors without lag.
  ro.motor_time_constant = p.motor_time_constant;
  return sc;
}

// Draws [first, first + count), count <= sim::kBatchLanes, flown together on the batched
// engine, one draw per lane; the same numbers as run_draw gives each of them.
void run_batch_of_draws(const CampaignSetup& setup, long first, long count, DrawResult* out) {
  const spec::VerificationSettings& v = setup.spec->verification;
  for (long l = 0; l < count; ++l) {
    out[l].index = first + l;
    out[l].parameters = sample_parameters(v, setup.seed, static_cast<std::uint64_t>(first + l));
  }
  for (std::size_t i = 0; i < v.scenarios.size(); ++i) {
    std::vector<sim::Scenario> scenarios;
    std::vector<runs::RunOptions> options(static_cast<std::size_t>(count));
    for (long l = 0; l < count; ++l)
      scenarios.push_back(draw_scenario(setup, out[l].parameters, static_cast<std::uint64_t>(first + l), i,
                                        options[static_cast<std::size_t>(l)]));
    const std::vector<sim::Metrics> metrics = runs::run_scenario_batch(*setup.spec, scenarios, options);
    for (long l = 0; l < count; ++l) {
      const ScenarioOutcome o = outcome_of(metrics[static_cast<std::size_t>(l)]);
      out[l].failures |= judge(o, v);
      out[l].scenarios.push_back(o);
    }
  }
}

}  // namespace

DrawResult run_draw(const CampaignSetup& setup, long index, std::vector<sim::SimulationResult>* traces) {
  const spec::Spec& s = *setup.spec;
  const spec::VerificationSettings& v = s.verification;
  DrawResult r;
  r.index = index;
  const auto draw = static_cast<std::uint64_t>(index);
  r.parameters = sample_parameters(v, setup.seed, draw);
  for (std::size_t i = 0; i < v.scenarios.size(); ++i) {
    runs::RunOptions ro;
    const sim::Scenario sc = draw_scenario(setup, r.parameters, draw, i, ro);
    ro.record_trace = traces != nullptr;
    sim::SimulationResult res = runs::run_scenario(s, sc, ro);
    const ScenarioOutcome o = outcome_of(res.metrics);
    r.failures |= judge(o, v);
    r.scenarios.push_back(o);
    if (traces) traces->push_back(std::move(res));
  }
  return r;
}

std::vector<DrawResult> run_draws(const CampaignSetup& setup, long first, long count, int threads,
                                  const DrawProgress& progress) {
  std::vector<DrawResult> out(static_cast<std::size_t>(std::max(0L, count)));
  // The threads share out batches of lanes; a draw's numbers do not depend on its batch.
  constexpr long kLanes = sim::kBatchLanes;
  const long batches = (static_cast<long>(out.size()) + kLanes - 1) / kLanes;
  tuning::ThreadPool pool(threads);
  std::mutex m;
  long done = 0;
  pool.run(static_cast<std::size_t>(batches), [&](std::size_t b) {
    const long lo = static_cast<long>(b) * kLanes, n = std::min(kLanes, count - lo);
    run_batch_of_draws(setup, first + lo, n, out.data() + lo);
    if (progress) {
      std::lock_guard<std::mutex> lock(m);
      for (long l = 0; l < n; ++l) progress(++done, count);
    }
  });
  return out;
}

}  // namespace rotorforge::verify
