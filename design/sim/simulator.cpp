#include "design/sim/simulator.hpp"

#include <cmath>
#include <cstdio>

namespace rotorforge::sim {

void rk4_step(const model::Plant& plant, const model::PlantInput& in, double h, model::State& x) noexcept {
  model::State k1, k2, k3, k4, tmp;
  const model::ResolvedInput r = plant.resolve(in);  // held over the step
  plant.derivative(x, r, k1);
  for (int i = 0; i < kStateSize; ++i) tmp[i] = x[i] + 0.5 * h * k1[i];
  plant.derivative(tmp, r, k2);
  for (int i = 0; i < kStateSize; ++i) tmp[i] = x[i] + 0.5 * h * k2[i];
  plant.derivative(tmp, r, k3);
  for (int i = 0; i < kStateSize; ++i) tmp[i] = x[i] + h * k3[i];
  plant.derivative(tmp, r, k4);
  const double h6 = h / 6.0;
  for (int i = 0; i < kStateSize; ++i) x[i] += h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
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
  constexpr double kSingular = M_PI / 2 - 1e-3;
  if (std::fabs(x[kPhi]) > kSingular || std::fabs(x[kTheta]) > kSingular)
    return "roll or pitch reached +-pi/2 (singular attitude)";
  return {};
}

}  // namespace rotorforge::sim
