#include "design/observer/selection_json.hpp"

namespace rotorforge::observer {

nlohmann::ordered_json selection_to_json(const ObserverSelection& s) {
  nlohmann::ordered_json j;
  const SelectionCandidate& b = s.best();
  j["gamma"] = b.gamma;
  j["decay_rate"] = b.decay_rate;
  j["noise_free_rms_error"] = b.noise_free_error;
  j["noisy_rms_error"] = b.noisy_error;
  nlohmann::ordered_json noise = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < s.design.problem.measurement_noise.size(); ++i)
    noise.push_back(s.design.problem.measurement_noise(i));
  j["measurement_noise"] = noise;
  j["candidates"] = s.candidates.size();
  std::size_t certified = 0;
  for (const SelectionCandidate& c : s.candidates) certified += c.certified ? 1 : 0;
  j["certified_candidates"] = certified;
  j["seconds"] = s.seconds;
  return j;
}

}  // namespace rotorforge::observer
