#include "design/sim/simulator.hpp"

#include <cmath>
#include <cstdio>

namespace rotorforge::sim {

void rk4_step(const model::Plant& plant, const model::PlantInput& in, double h, model::State& x) noexcept {
  // The input is resolved once: it is held over the step.
  model::plant_rk4_step(plant.model(), plant.coefficients(), plant.resolve(in), h, x);
}

std::string divergence_reason(const FlightCheck& c, double bound) {
  switch (c.kind) {
    case FlightCheck::Kind::kFlying: return {};
    case FlightCheck::Kind::kNonFinite: return "non-finite state (entry " + std::to_string(c.entry) + ")";
    case FlightCheck::Kind::kBeyondBound: {
      char buf[96];
      std::snprintf(buf, sizeof buf, "position error %.3g m beyond the bound %.3g m", c.position_error, bound);
      return buf;
    }
    case FlightCheck::Kind::kSingularAttitude: return "roll or pitch reached +-pi/2 (singular attitude)";
  }
  return {};
}

}  // namespace rotorforge::sim
