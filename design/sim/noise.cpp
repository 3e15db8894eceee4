#include "design/sim/noise.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotorforge::sim {

NoiseSpec unit_band_limited(double sample_time, int channels, std::uint64_t seed) {
  NoiseSpec n;
  n.enabled = true;
  n.power = sample_time;
  n.sample_time = sample_time;
  n.clip = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 6; ++c) n.channels[static_cast<std::size_t>(c)] = c < channels;
  n.seed = seed;
  return n;
}

BandLimitedNoise::BandLimitedNoise(const NoiseSpec& spec)
    : spec_(spec), stddev_(std::sqrt(spec.power / spec.sample_time)) {
  // Without noise nothing is drawn (sample() writes zeros): the six seed_seq seedings, a
  // visible share of a short run, are skipped.
  if (!spec.enabled) return;
  for (int c = 0; c < 6; ++c) {
    // Distinct, reproducible streams per channel.
    std::seed_seq seq{static_cast<std::uint32_t>(spec.seed), static_cast<std::uint32_t>(spec.seed >> 32),
                      static_cast<std::uint32_t>(c + 1)};
    rng_[c].seed(seq);
  }
}

void BandLimitedNoise::draw() {
  for (int c = 0; c < 6; ++c) {
    const double v = stddev_ * normal_(rng_[c]);
    normal_.reset();  // keep each channel's stream independent of the others' draws
    held_[c] = spec_.channels[c] ? std::clamp(v, -spec_.clip, spec_.clip) : 0.0;
  }
  ++next_index_;
}

void BandLimitedNoise::sample(double t, double (&out)[6]) {
  if (!spec_.enabled) {
    for (double& o : out) o = 0.0;
    return;
  }
  // A small tolerance so that t = k * sample_time computed by accumulation lands in k.
  const long index = static_cast<long>(std::floor(t / spec_.sample_time + 1e-9));
  while (next_index_ <= index) draw();
  for (int c = 0; c < 6; ++c) out[c] = held_[c];
}

}  // namespace rotorforge::sim
