#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "runtime/mixer.hpp"

namespace rotorforge {
namespace {

TEST(Mixer, GyroSpeedCountsRotorsBelowZeroOrNaNAsStoppedAndSignedZerosAlike) {
  // GIVEN rotor requests with a negative, a NaN, a +0 and a -0 entry WHEN varpi is formed
  // THEN those rotors add nothing and the sum has the bits of the positive rotors' alone
  const Mixer<double> mixer(paper_vehicle<double>(), INFINITY);
  const double* spin = mixer.effectiveness().spin;
  const double w[4] = {1.6e6, -2.0e5, 0.0, std::nan("")};
  EXPECT_EQ(mixer.gyro_speed(w), 0.0 + spin[0] * std::sqrt(1.6e6));
  const double zeros[4] = {-0.0, 0.0, -0.0, 0.0};
  const double varpi = mixer.gyro_speed(zeros);
  EXPECT_EQ(varpi, 0.0);
  EXPECT_FALSE(std::signbit(varpi));
  const double mixed[4] = {-0.0, 2.5e6, -0.0, 1.0e6};
  const double plain[4] = {0.0, 2.5e6, 0.0, 1.0e6};
  EXPECT_EQ(mixer.gyro_speed(mixed), mixer.gyro_speed(plain));
}

TEST(Mixer, RoundTripsInputsThroughSquaredRotorSpeeds) {
  const Mixer<double> mixer(paper_vehicle<double>(), INFINITY);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> torque(-0.05, 0.05), thrust(5.0, 15.0);
  for (int n = 0; n < 1000; ++n) {
    const double u[4] = {torque(rng), torque(rng), torque(rng) * 0.01, thrust(rng)};
    double req[4], w[4], back[4];
    const bool sat = mixer.to_rotor_speeds_squared(u, req, w);
    mixer.to_inputs(req, back);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(back[i], u[i], 1e-12 * (1 + std::fabs(u[i])));
    if (!sat) {
      for (int i = 0; i < 4; ++i) EXPECT_EQ(w[i], req[i]);
    }
  }
}

TEST(Mixer, ClipsToTheRotorLimitsAndSaysSo) {
  const double max_speed = 1500.0;
  const Mixer<double> mixer(paper_vehicle<double>(), max_speed);
  // A yaw request far beyond what tau can give: some Omega^2 would be negative.
  const double u[4] = {0, 0, 5.0, 9.81};
  double req[4], w[4];
  EXPECT_TRUE(mixer.to_rotor_speeds_squared(u, req, w));
  bool negative = false;
  for (int i = 0; i < 4; ++i) {
    negative |= req[i] < 0;
    EXPECT_GE(w[i], 0.0);
    EXPECT_LE(w[i], max_speed * max_speed);
  }
  EXPECT_TRUE(negative);
  // Hover is realisable: about 1283 rad/s per rotor (ERRATA).
  const double hover[4] = {0, 0, 0, 9.81};
  EXPECT_FALSE(mixer.to_rotor_speeds_squared(hover, req, w));
  EXPECT_NEAR(std::sqrt(w[0]), 1283.0, 1.0);
}

}  // namespace
}  // namespace rotorforge
