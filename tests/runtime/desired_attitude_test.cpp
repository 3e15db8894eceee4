// The desired attitude by the exact inverse of (41), ERRATA item 11, versus the printed (42).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "runtime/desired_attitude.hpp"

namespace rotorforge {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Draw {
  double roll, pitch, yaw, thrust;
};

Draw random_draw(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> tilt(-1.2, 1.2), yaw(-kPi, kPi), thrust(0.5, 40.0);
  return Draw{tilt(rng), tilt(rng), yaw(rng), thrust(rng)};
}

TEST(DesiredAttitude, ExactInverseRecoversTheVirtualControls) {
  // GIVEN random attitudes (|phi|, |theta| < 1.2 rad, any yaw) and thrusts
  std::mt19937_64 rng(20160801);
  for (int i = 0; i < 10000; ++i) {
    const Draw d = random_draw(rng);
    double v[3];
    virtual_controls(d.roll, d.pitch, d.yaw, d.thrust, v);
    // WHEN v2, v4, v6 are inverted with psi = psi_r
    const DesiredAttitude<double> a = desired_attitude(v[0], v[1], v[2], d.yaw, 1.5, 1e-9);
    // THEN the attitude and thrust are recovered and (41) gives v back to 1e-12
    double back[3];
    virtual_controls(a.roll, a.pitch, a.yaw, a.thrust, back);
    const double scale = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int j = 0; j < 3; ++j) ASSERT_NEAR(back[j], v[j], 1e-12 * scale) << i;
    ASSERT_NEAR(a.roll, d.roll, 1e-9) << i;
    ASSERT_NEAR(a.pitch, d.pitch, 1e-9) << i;
    ASSERT_NEAR(a.thrust, d.thrust, 1e-12 * d.thrust) << i;
    ASSERT_FALSE(a.clamped);
  }
}

TEST(DesiredAttitude, PrintedEq42DoesNotRecoverTheVirtualControls) {
  // GIVEN the same kind of draws, with yaw away from the printed form's own singularities
  std::mt19937_64 rng(20160801);
  int failures = 0, draws = 0;
  for (int i = 0; i < 2000; ++i) {
    const Draw d = random_draw(rng);
    double v[3];
    virtual_controls(d.roll, d.pitch, d.yaw, d.thrust, v);
    // WHEN inverted by (42) as printed and mapped forward by (41)
    const DesiredAttitude<double> p = printed_eq42(v[0], v[1], v[2], d.yaw);
    double back[3];
    virtual_controls(p.roll, p.pitch, p.yaw, p.thrust, back);
    const double scale = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    double err = 0.0;
    for (int j = 0; j < 3; ++j) err = std::fmax(err, std::fabs(back[j] - v[j]));
    ++draws;
    // THEN v is not reproduced (NaN from its singular cases counts as not reproduced)
    if (!(err < 1e-3 * scale)) ++failures;
  }
  EXPECT_GT(failures, draws * 99 / 100);
}

TEST(DesiredAttitude, PrintedEq42FailsEvenForLevelHover) {
  // GIVEN level hover, v = (0, 0, g), psi_r = 0: the exact inverse gives U4 = g
  const double g = 9.81;
  const DesiredAttitude<double> exact = desired_attitude(0.0, 0.0, g, 0.0, 1.2, 0.981);
  EXPECT_DOUBLE_EQ(exact.thrust, g);
  EXPECT_EQ(exact.roll, 0.0);
  EXPECT_EQ(exact.pitch, 0.0);
  // WHEN the printed (42) is used THEN U4 = a^2 d^2 v6^2 / (a d) = g^2, not g
  const DesiredAttitude<double> printed = printed_eq42(0.0, 0.0, g, 0.0);
  EXPECT_NEAR(printed.thrust, g * g, 1e-9);
}

TEST(DesiredAttitude, DownwardDemandIsClampedToTheMinimumVerticalAcceleration) {
  // GIVEN v6 <= 0 (the position loop asks to be pulled down) and a 0.1 g minimum
  const double min_vz = 0.981;
  for (double v6 : {0.0, -3.0, -1e6}) {
    const DesiredAttitude<double> a = desired_attitude(0.5, -0.2, v6, 0.3, 1.2, min_vz);
    // THEN the inversion uses v6 = min, flags the clamp and stays finite with U4 > 0
    EXPECT_TRUE(a.clamped) << v6;
    EXPECT_GT(a.thrust, 0.0);
    double back[3];
    virtual_controls(a.roll, a.pitch, a.yaw, a.thrust, back);
    EXPECT_NEAR(back[2], min_vz, 1e-12) << v6;
  }
}

TEST(DesiredAttitude, TiltBeyondTheLimitIsClippedAndFlagged) {
  // GIVEN a demand for 80 degrees of pitch and a 1.2 rad limit
  double v[3];
  virtual_controls(0.0, 80.0 * kPi / 180.0, 0.0, 20.0, v);
  const DesiredAttitude<double> a = desired_attitude(v[0], v[1], v[2], 0.0, 1.2, 0.981);
  // THEN pitch is 1.2 exactly, the clamp is flagged, the thrust keeps the magnitude
  EXPECT_EQ(a.pitch, 1.2);
  EXPECT_TRUE(a.clamped);
  EXPECT_NEAR(a.thrust, 20.0, 1e-12);
  // and the same for roll, on the other side
  virtual_controls(-1.4, 0.0, 0.7, 15.0, v);
  const DesiredAttitude<double> b = desired_attitude(v[0], v[1], v[2], 0.7, 1.2, 0.981);
  EXPECT_EQ(b.roll, -1.2);
  EXPECT_TRUE(b.clamped);
}

TEST(DesiredAttitude, LargeFiniteDemandsDoNotOverflow) {
  // GIVEN entries whose squares overflow a double WHEN inverted THEN U4 is finite
  const DesiredAttitude<double> a = desired_attitude(1e200, -1e200, 1e200, 0.2, 1.2, 0.981);
  EXPECT_TRUE(std::isfinite(a.thrust));
  EXPECT_NEAR(a.thrust / 1e200, std::sqrt(3.0), 1e-12);
}

TEST(DesiredAttitude, FloatInverseIsAccurate) {
  float v[3];
  virtual_controls(0.3f, -0.5f, 1.0f, 12.0f, v);
  const DesiredAttitude<float> a = desired_attitude(v[0], v[1], v[2], 1.0f, 1.2f, 0.981f);
  EXPECT_NEAR(a.roll, 0.3f, 1e-5f);
  EXPECT_NEAR(a.pitch, -0.5f, 1e-5f);
  EXPECT_NEAR(a.thrust, 12.0f, 1e-4f);
}

}  // namespace
}  // namespace rotorforge
