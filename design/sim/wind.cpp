#include "design/sim/wind.hpp"

#include <cmath>

namespace rotorforge::sim {

WindField::WindField(const WindSpec& spec, const VehicleParams<double>& plant) noexcept
    : spec_(spec), rng_(spec.seed, spec.draw, spec.stream) {
  for (int i = 0; i < 3; ++i) drag_per_mass_[i] = plant.translational_drag[i] / plant.mass;
  if (spec_.gust_intensity > 0) {
    // x_(k+1) = a x_k + sigma sqrt(1 - a^2) n_k keeps the variance sigma^2 at every sample.
    decay_ = std::exp(-spec_.gust_sample_time / spec_.gust_time_constant);
    innovation_ = spec_.gust_intensity * std::sqrt(1.0 - decay_ * decay_);
    for (double& g : gust_) g = spec_.gust_intensity * rng_.normal();
  }
  velocity_ = spec_.mean;
}

void WindField::add_acceleration(double t, double (&disturbance)[6]) noexcept {
  if (spec_.gust_intensity > 0) {
    // Advance to the sample interval that contains t; index 0 is the stationary start.
    const long index = static_cast<long>(std::floor(t / spec_.gust_sample_time + 1e-9));
    for (; next_index_ < index; ++next_index_)
      for (double& g : gust_) g = decay_ * g + innovation_ * rng_.normal();
    for (int i = 0; i < 3; ++i) velocity_[i] = spec_.mean[i] + gust_[i];
  }
  for (int i = 0; i < 3; ++i) disturbance[3 + i] += drag_per_mass_[i] * velocity_[i];
}

}  // namespace rotorforge::sim
