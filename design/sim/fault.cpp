#include "design/sim/fault.hpp"

#include <cmath>

namespace rotorforge::sim {

FaultSpec FaultSpec::paper_steps() {
  FaultSpec f;
  f.kind = Kind::kSteps;
  // The printed cases overlap at t = 20; ERRATA reads them as disjoint: 1.5 holds on
  // [7, 20] and 0.5 after 20 s.
  f.times = {0.0, 7.0, 20.0};
  f.levels = {1.0, 1.5, 0.5};
  return f;
}

FaultSpec FaultSpec::paper_sine() {
  FaultSpec f;
  f.kind = Kind::kSine;
  f.amplitude = 1.5;
  f.frequency = 1.0;
  return f;
}

double FaultSpec::value(double t) const noexcept {
  switch (kind) {
    case Kind::kNone: return 0.0;
    case Kind::kSine: return amplitude * std::sin(frequency * t);
    case Kind::kSteps: {
      double v = 0.0;
      for (std::size_t i = 0; i < times.size() && i < levels.size(); ++i) {
        // "after 20 s": the last level starts strictly after its time.
        const bool last = i + 1 == times.size() && i > 0;
        if (last ? t > times[i] : t >= times[i]) v = levels[i];
      }
      return v;
    }
  }
  return 0.0;
}

std::vector<double> FaultSpec::step_times() const {
  if (kind != Kind::kSteps) return {};
  return times;
}

const char* to_string(FaultSpec::Kind k) noexcept {
  switch (k) {
    case FaultSpec::Kind::kNone: return "none";
    case FaultSpec::Kind::kSteps: return "steps";
    case FaultSpec::Kind::kSine: return "sine";
  }
  return "?";
}

bool parse_fault_kind(const std::string& name, FaultSpec::Kind& out) noexcept {
  if (name == "none") { out = FaultSpec::Kind::kNone; return true; }
  if (name == "steps") { out = FaultSpec::Kind::kSteps; return true; }
  if (name == "sine") { out = FaultSpec::Kind::kSine; return true; }
  return false;
}

}  // namespace rotorforge::sim
