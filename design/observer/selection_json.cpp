#include "design/observer/selection_json.hpp"

#include <cmath>

namespace rotorforge::observer {

namespace {

// The parts both selection blocks write alike.
nlohmann::ordered_json requirements_json(const EstimationRequirements& r) {
  nlohmann::ordered_json req;
  if (r.step_settling_time) req["step_settling_time"] = *r.step_settling_time;
  if (r.sine_rms_error) req["sine_rms_error"] = *r.sine_rms_error;
  return req;
}

nlohmann::ordered_json noise_json(const ObserverSelection& s) {
  nlohmann::ordered_json noise = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < s.design.problem.measurement_noise.size(); ++i)
    noise.push_back(s.design.problem.measurement_noise(i));
  return noise;
}

void counts_json(const ObserverSelection& s, nlohmann::ordered_json& j) {
  j["candidates"] = s.candidates.size();
  std::size_t certified = 0;
  for (const SelectionCandidate& c : s.candidates) certified += c.certified ? 1 : 0;
  j["certified_candidates"] = certified;
}

}  // namespace

nlohmann::ordered_json selection_to_json(const ObserverSelection& s) {
  nlohmann::ordered_json j;
  const SelectionCandidate& b = s.best();
  j["gamma"] = b.gamma;
  j["decay_rate"] = b.decay_rate;
  j["objective"] = objective_name(b.objective);
  j["noise_free_rms_error"] = b.noise_free_error;
  j["noisy_rms_error"] = b.noisy_error;
  // Infinity (a step that never settles) has no JSON number: such a candidate is only ever
  // chosen when no requirement is set, and then the figure is written as null.
  j["step_settling_time"] = std::isfinite(b.step_settling_time) ? nlohmann::ordered_json(b.step_settling_time)
                                                                : nlohmann::ordered_json();
  j["sine_rms_error"] = b.sine_error;
  j["sine_frequency"] = s.requirements.sine_frequency;
  if (s.requirements.any()) {
    j["requirements"] = requirements_json(s.requirements);
    j["requirements_met"] = s.requirements_met;
  }
  j["measurement_noise"] = noise_json(s);
  counts_json(s, j);
  j["seconds"] = s.seconds;
  return j;
}

nlohmann::ordered_json channel_selection_to_json(const ObserverSelection& s) {
  nlohmann::ordered_json j;
  nlohmann::ordered_json channels = nlohmann::ordered_json::array();
  for (const SelectionCandidate& c : s.channels) {
    nlohmann::ordered_json e;
    e["gamma"] = c.gamma;
    e["noise_free_rms_error"] = c.noise_free_error;
    e["noisy_rms_error"] = c.noisy_error;
    e["noise_rms_error"] = c.noise_error;
    e["step_settling_time"] =
        std::isfinite(c.step_settling_time) ? nlohmann::ordered_json(c.step_settling_time) : nlohmann::ordered_json();
    e["meets_requirements"] = c.meets_requirements;
    channels.push_back(e);
  }
  j["channels"] = channels;
  j["measurement_noise"] = noise_json(s);
  j["noise_sample_time"] = s.design.problem.noise_sample_time;
  if (s.requirements.any()) j["requirements"] = requirements_json(s.requirements);
  j["requirements_met"] = s.requirements_met;
  counts_json(s, j);
  // No wall time: the block is part of every design.json, whose bytes a design repeats
  // (report.md gives the selection time).
  return j;
}

}  // namespace rotorforge::observer
