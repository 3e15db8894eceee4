// Measurement noise: what the controller reads is the state plus white Gaussian noise, one
// sample per control step, with a standard deviation per kind of state (roll/pitch/yaw
// angles, their rates, positions, velocities). The plant and the metrics keep the true
// state. The numbers come from a counter stream (counter_rng.hpp).
#pragma once

#include <cstdint>

#include "design/sim/counter_rng.hpp"
#include "runtime/types.hpp"

namespace rotorforge::sim {

struct SensorNoiseSpec {
  double angle = 0.0;     // [rad]
  double rate = 0.0;      // [rad/s]
  double position = 0.0;  // [m]
  double velocity = 0.0;  // [m/s]
  std::uint64_t seed = 1, draw = 0, stream = 0;
  bool enabled() const noexcept { return angle > 0 || rate > 0 || position > 0 || velocity > 0; }
};

class SensorNoise {
 public:
  explicit SensorNoise(const SensorNoiseSpec& spec) noexcept;
  // Adds one sample of noise to each of the 12 states (eq. 8 order).
  void corrupt(double (&x)[kStateSize]) noexcept;

 private:
  CounterStream rng_;
  double stddev_[kStateSize];
};

}  // namespace rotorforge::sim
