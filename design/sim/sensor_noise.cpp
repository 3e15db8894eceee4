#include "design/sim/sensor_noise.hpp"

namespace rotorforge::sim {

SensorNoise::SensorNoise(const SensorNoiseSpec& spec) noexcept : rng_(spec.seed, spec.draw, spec.stream) {
  // Eq. (8): [phi, dphi, theta, dtheta, psi, dpsi, x, dx, y, dy, z, dz].
  for (int i = 0; i < kStateSize; ++i) {
    const bool derivative = i % 2 == 1;
    stddev_[i] = i < 6 ? (derivative ? spec.rate : spec.angle) : (derivative ? spec.velocity : spec.position);
  }
}

void SensorNoise::corrupt(double (&x)[kStateSize]) noexcept {
  for (int i = 0; i < kStateSize; ++i) x[i] += stddev_[i] * rng_.normal();
}

}  // namespace rotorforge::sim
