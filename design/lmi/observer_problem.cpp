#include "design/lmi/observer_problem.hpp"

namespace rotorforge::observer {

std::string law_name(Law law) { return law == Law::adaptive ? "adaptive" : "fast"; }

std::string objective_name(ObjectiveKind kind) {
  switch (kind) {
    case ObjectiveKind::feasibility:
      return "feasibility";
    case ObjectiveKind::decay_rate:
      return "decay_rate";
    case ObjectiveKind::min_gain:
      return "min_gain";
    case ObjectiveKind::hinf:
      return "hinf";
  }
  return "unknown";
}

std::optional<Law> law_from_name(const std::string& name) {
  if (name == "adaptive") return Law::adaptive;
  if (name == "fast") return Law::fast;
  return std::nullopt;
}

std::optional<ObjectiveKind> objective_from_name(const std::string& name) {
  for (ObjectiveKind k :
       {ObjectiveKind::feasibility, ObjectiveKind::decay_rate, ObjectiveKind::min_gain, ObjectiveKind::hinf})
    if (objective_name(k) == name) return k;
  return std::nullopt;
}

}  // namespace rotorforge::observer
