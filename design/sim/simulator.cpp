#include "design/sim/simulator.hpp"

#include <cmath>
#include <cstdio>

namespace rotorforge::sim {

void rk4_step(const model::Plant& plant, const model::PlantInput& in, double h, model::State& x) noexcept {
  // The input is resolved once: it is held over the step.
  model::plant_rk4_step(plant.model(), plant.coefficients(), plant.resolve(in), h, x);
}

std::string divergence_reason(const model::State& x, const Reference<double>& r, double bound) {
  for (int i = 0; i < kStateSize; ++i) {
    if (!std::isfinite(x[i])) return "non-finite state (entry " + std::to_string(i) + ")";
  }
  const double ep = position_error(x, r);
  if (ep > bound) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "position error %.3g m beyond the bound %.3g m", ep, bound);
    return buf;
  }
  // Roll or pitch reaching +-pi/2: W(xi) of (2b) is singular and the vehicle has flipped.
  if (std::fabs(x[kPhi]) > kSingularAttitude || std::fabs(x[kTheta]) > kSingularAttitude)
    return "roll or pitch reached +-pi/2 (singular attitude)";
  return {};
}

}  // namespace rotorforge::sim
