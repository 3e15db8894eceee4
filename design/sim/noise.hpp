// Band-limited white noise as Simulink's block: a Gaussian sample of variance
// power / sample_time, held for each sample time (ERRATA "values the paper leaves out"),
// then clipped to +-clip (Section V, scenario III). Deterministic for a seed; each channel
// has its own stream so enabling a channel does not change the others.
#pragma once

#include <array>
#include <cstdint>
#include <random>

namespace rotorforge::sim {

struct NoiseSpec {
  bool enabled = false;
  double power = 0.005;
  double sample_time = 0.01;  // [s]
  double clip = 0.3;
  // phi, theta, psi, x, y, z acceleration channels of (9) (default: all six).
  std::array<bool, 6> channels = {true, true, true, true, true, true};
  std::uint64_t seed = 1;
};

// The same generator at unit variance, unclipped, on the first `channels` (<= 6) channels:
// power = sample time makes each held sample's variance 1, so that a caller scales channel i
// by its own standard deviation (the observer's measurement noise, observer.measurement_noise).
NoiseSpec unit_band_limited(double sample_time, int channels, std::uint64_t seed);

class BandLimitedNoise {
 public:
  explicit BandLimitedNoise(const NoiseSpec& spec);
  // The held noise on each channel at time t (t must not decrease between calls).
  void sample(double t, double (&out)[6]);

 private:
  void draw();
  NoiseSpec spec_;
  double stddev_;
  long next_index_ = 0;  // index of the next sample interval to draw
  std::array<std::mt19937_64, 6> rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double held_[6] = {0, 0, 0, 0, 0, 0};
};

}  // namespace rotorforge::sim
