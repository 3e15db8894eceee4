#include <gtest/gtest.h>

#include <cmath>

#include "design/sim/noise.hpp"

namespace rotorforge::sim {
namespace {

TEST(BandLimitedNoise, HasVariancePowerOverSampleTimeAndIsHeld) {
  NoiseSpec s;
  s.enabled = true;
  s.clip = 1e9;  // no clipping: check the Gaussian itself
  BandLimitedNoise n(s);
  double sum = 0, sq = 0;
  const int samples = 20000;
  double out[6], prev[6];
  for (int k = 0; k < samples; ++k) {
    n.sample(k * s.sample_time, out);
    sum += out[0];
    sq += out[0] * out[0];
    // Held: the same value anywhere inside the sample interval.
    n.sample(k * s.sample_time + 0.5 * s.sample_time, prev);
    EXPECT_EQ(prev[0], out[0]);
  }
  const double mean = sum / samples, var = sq / samples - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.03);
  EXPECT_NEAR(var, s.power / s.sample_time, 0.03);
}

TEST(BandLimitedNoise, IsClippedDeterministicAndChannelSelectable) {
  NoiseSpec s;
  s.enabled = true;
  s.channels = {false, false, true, false, false, true};
  BandLimitedNoise a(s), b(s);
  s.seed = 2;
  BandLimitedNoise c(s);
  bool differs = false;
  for (int k = 0; k < 1000; ++k) {
    double x[6], y[6], z[6];
    a.sample(k * 0.01, x);
    b.sample(k * 0.01, y);
    c.sample(k * 0.01, z);
    for (int i = 0; i < 6; ++i) {
      EXPECT_EQ(x[i], y[i]);
      EXPECT_LE(std::fabs(x[i]), 0.3);
    }
    EXPECT_EQ(x[0], 0.0);
    EXPECT_EQ(x[3], 0.0);
    differs |= x[2] != z[2];
  }
  EXPECT_TRUE(differs);
}

TEST(BandLimitedNoise, DisabledIsZero) {
  BandLimitedNoise n(NoiseSpec{});
  double out[6];
  n.sample(1.0, out);
  for (double v : out) EXPECT_EQ(v, 0.0);
}

}  // namespace
}  // namespace rotorforge::sim
