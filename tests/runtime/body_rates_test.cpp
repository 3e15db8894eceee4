// The estimator's entry point: update_body_rates() on the gyro's body rates, with the
// attitude from a quaternion, must command what update() commands on the Euler form of the
// same state (runtime/euler_kinematics.hpp, the exact inverse of (2b)).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "runtime/controller.hpp"
#include "runtime/euler_kinematics.hpp"
#include "tests/runtime/closed_loop.hpp"

namespace rotorforge {
namespace {

// q = qz(psi) qy(theta) qx(phi), the Hamilton quaternion of R = Rz Ry Rx.
void quaternion_from_euler(double phi, double theta, double psi, double (&q)[4]) {
  const double cr = std::cos(phi / 2), sr = std::sin(phi / 2);
  const double cp = std::cos(theta / 2), sp = std::sin(theta / 2);
  const double cy = std::cos(psi / 2), sy = std::sin(psi / 2);
  q[0] = cr * cp * cy + sr * sp * sy;
  q[1] = sr * cp * cy - cr * sp * sy;
  q[2] = cr * sp * cy + sr * cp * sy;
  q[3] = cr * cp * sy - sr * sp * cy;
}

TEST(EulerFromQuaternion, RecoversTheAnglesOfAnyScaleAndSign) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-3.1, 3.1), tilt(-1.5, 1.5), scale(0.2, 5.0);
  for (int n = 0; n < 2000; ++n) {
    // GIVEN a random attitude as a quaternion of any length, either sign
    const double phi = angle(rng), theta = tilt(rng), psi = angle(rng);
    double q[4];
    quaternion_from_euler(phi, theta, psi, q);
    const double s = (n % 2 ? -1.0 : 1.0) * scale(rng);
    for (double& c : q) c *= s;
    // WHEN converted back THEN the ZYX angles are the ones it was made from
    double e[3];
    euler_from_quaternion(q, e);
    EXPECT_NEAR(e[0], phi, 1e-13);
    EXPECT_NEAR(e[1], theta, 1e-13);
    EXPECT_NEAR(e[2], psi, 1e-13);
  }
}

TEST(EulerFromQuaternion, KeepsPrecisionNearPitchNinetyDegrees) {
  // asin(R31) would lose half the digits here; atan2 of the matrix entries does not.
  const double theta = 1.5707963267948966 - 1e-7;
  double q[4], e[3];
  quaternion_from_euler(0.0, theta, 0.0, q);
  euler_from_quaternion(q, e);
  EXPECT_NEAR(e[1], theta, 1e-15);
}

TEST(EulerRates, InverseOfBodyRates) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> tilt(-1.4, 1.4), rate(-5.0, 5.0);
  for (int n = 0; n < 1000; ++n) {
    const double phi = tilt(rng), theta = tilt(rng);
    const double rates[3] = {rate(rng), rate(rng), rate(rng)};
    double pqr[3], back[3];
    body_rates_from_euler_rates(phi, theta, rates, pqr);
    euler_rates_from_body_rates(phi, theta, pqr, back);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], rates[i], 1e-12 * (1 + std::fabs(rates[i])));
  }
  // A pure roll rate about body x is dphi alone, whatever the attitude.
  const double pqr[3] = {1.0, 0.0, 0.0};
  double rates[3];
  euler_rates_from_body_rates(0.4, -0.7, pqr, rates);
  EXPECT_DOUBLE_EQ(rates[0], 1.0);
  EXPECT_DOUBLE_EQ(rates[1], 0.0);
  EXPECT_DOUBLE_EQ(rates[2], 0.0);
}

// Flies two controllers in lockstep on random states: one on the Euler form, one on the
// quaternion + gyro form of the same state.
TEST(UpdateBodyRates, EqualsUpdateOnTheEulerForm) {
  ControllerConfig<double> config = testing::paper_config<double>();
  config.max_rotor_speed = 1924.0;  // the allocation's branches are exercised too
  Controller<double> euler_ctrl(config), body_ctrl(config);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> tilt(-1.2, 1.2), yaw(-3.1, 3.1), rate(-3.0, 3.0), pos(-2.0, 2.0);
  int saturated = 0;
  for (int n = 0; n < 3000; ++n) {
    // GIVEN a random state and reference
    double x[12];
    x[kPhi] = tilt(rng);
    x[kTheta] = tilt(rng);
    x[kPsi] = yaw(rng);
    x[kDPhi] = rate(rng);
    x[kDTheta] = rate(rng);
    x[kDPsi] = rate(rng);
    for (int i = kX; i < kStateSize; ++i) x[i] = pos(rng);
    Reference<double> r{{pos(rng), pos(rng), pos(rng)}, {rate(rng), rate(rng), rate(rng)},
                        {rate(rng), rate(rng), rate(rng)}, yaw(rng), rate(rng), rate(rng)};
    // ... and its estimator form: attitude as a quaternion, rates from the gyro
    double q[4], e[3], pqr[3];
    quaternion_from_euler(x[kPhi], x[kTheta], x[kPsi], q);
    euler_from_quaternion(q, e);
    const double rates[3] = {x[kDPhi], x[kDTheta], x[kDPsi]};
    body_rates_from_euler_rates(x[kPhi], x[kTheta], rates, pqr);
    double xb[12];
    for (int i = 0; i < 12; ++i) xb[i] = x[i];
    xb[kPhi] = e[0];
    xb[kTheta] = e[1];
    xb[kPsi] = e[2];
    xb[kDPhi] = pqr[0];
    xb[kDTheta] = pqr[1];
    xb[kDPsi] = pqr[2];
    // WHEN both controllers step
    const Command<double> a = euler_ctrl.update(x, r);
    const Command<double> b = body_ctrl.update_body_rates(xb, r);
    // THEN they command the same, to 1e-12 relative
    ASSERT_EQ(a.status, b.status) << "sample " << n;
    for (int i = 0; i < 4; ++i) {
      ASSERT_NEAR(a.u[i], b.u[i], 1e-12 * (1 + std::fabs(a.u[i]))) << "sample " << n << " u" << i + 1;
      ASSERT_NEAR(a.rotor_speed_squared[i], b.rotor_speed_squared[i], 1e-12 * (1 + a.rotor_speed_squared[i]))
          << "sample " << n << " rotor " << i + 1;
    }
    saturated += (a.status & kStatusRotorSaturated) != 0u;
  }
  EXPECT_GT(saturated, 0);  // the comparison covered the allocation's limits
}

TEST(UpdateBodyRates, NearPitchNinetyDegreesGivesTheSafeCommandWithTheSingularBit) {
  Controller<double> ctrl(testing::paper_config<double>());
  double xb[12] = {};
  xb[kTheta] = 1.5;  // within 0.1 rad of pi/2
  xb[kDTheta] = 0.2;
  const Reference<double> r{};
  const Command<double> c = ctrl.update_body_rates(xb, r);
  EXPECT_NE(c.status & kStatusSingularAttitude, 0u);
  EXPECT_EQ(c.status & kStatusNonFiniteInput, 0u);
  EXPECT_EQ(c.u[0], 0.0);
  EXPECT_EQ(c.u[1], 0.0);
  EXPECT_EQ(c.u[2], 0.0);
  EXPECT_DOUBLE_EQ(c.u[3], ctrl.model().gravity);
  // A gyro NaN is a non-finite input, as in update().
  xb[kTheta] = 0.1;
  xb[kDPsi] = std::nan("");
  EXPECT_NE(ctrl.update_body_rates(xb, r).status & kStatusNonFiniteInput, 0u);
}

}  // namespace
}  // namespace rotorforge
