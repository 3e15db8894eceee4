// The attitude laws on the test plant: the sliding-mode law (43) and its Lyapunov
// function (18)-(19); the standard backstepping law and its Lyapunov function.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/attitude_backstepping.hpp"
#include "runtime/attitude_smc.hpp"
#include "tests/runtime/test_plant.hpp"

namespace rotorforge {
namespace {

using testing::TestPlant;

// A smooth desired attitude with exact derivatives.
AttitudeTarget<double> target_at(double t) {
  AttitudeTarget<double> d{};
  d.angle[0] = 0.2 * std::sin(t);
  d.rate[0] = 0.2 * std::cos(t);
  d.acceleration[0] = -0.2 * std::sin(t);
  d.angle[1] = 0.1 * std::cos(0.7 * t);
  d.rate[1] = -0.07 * std::sin(0.7 * t);
  d.acceleration[1] = -0.049 * std::cos(0.7 * t);
  d.angle[2] = 0.3 * std::sin(0.5 * t);
  d.rate[2] = 0.15 * std::cos(0.5 * t);
  d.acceleration[2] = -0.075 * std::sin(0.5 * t);
  return d;
}

// Start off the surfaces on all three axes: s(0) = (0.5, -0.2, 0.55).
void initial_state(double (&x)[12]) {
  for (double& xi : x) xi = 0.0;
  x[kPhi] = -0.15;
  x[kTheta] = 0.2;
  x[kPsi] = -0.2;
}

// A large gyroscopic speed, held in the plant and the law alike, so that a sign error in
// the a2/a5 terms (ERRATA items 2-3) would show in ds/dt.
constexpr double kVarpi = 2000.0;

TEST(AttitudeSmc, SignLawMakesVsDecreaseAndReachesTheSurfaces) {
  // GIVEN the sign law (43) with small k, as Table 1's inertias require
  const TestPlant plant;
  const double c[3] = {2.0, 2.0, 2.0}, k[3] = {0.3, 0.3, 0.3};
  const AttitudeSmc<double> law(plant.coefficients(), c, k, Switching::kSign, 0.0);
  const double h = 1e-3, threshold = 10.0 * 0.3 * h;  // ten times the per-step reach k h
  double x[12];
  initial_state(x);
  // WHEN the attitude loop is flown for 6 s
  double v_prev = 0.0, s_prev[3] = {0.0, 0.0, 0.0};
  bool prev_all_outside = false;
  int checked = 0, rate_checked = 0;
  double worst_rate_error = 0.0, late_max_s = 0.0;
  for (int step = 0; step < 6000; ++step) {
    const double t = step * h;
    double u[4];
    double torque[3];
    const AttitudeErrors<double> e = law.compute(x, kVarpi, target_at(t), torque);
    const double* s = e.surface;
    const double v = 0.5 * (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);  // (18)
    // THEN V_s decreased over every step that began with all |s_i| above the threshold
    if (step > 0 && prev_all_outside) {
      EXPECT_LT(v, v_prev) << "t=" << t;
      ++checked;
      // and each surface moved at ds_i/dt = -k_i sign(s_i) (16), (19)
      for (int i = 0; i < 3; ++i) {
        const double rate = (s[i] - s_prev[i]) / h;
        const double expected = -k[i] * (s_prev[i] > 0.0 ? 1.0 : -1.0);
        worst_rate_error = std::fmax(worst_rate_error, std::fabs(rate - expected));
        ++rate_checked;
      }
    }
    if (t > 5.0) {
      for (int i = 0; i < 3; ++i) late_max_s = std::fmax(late_max_s, std::fabs(s[i]));
    }
    prev_all_outside = std::fabs(s[0]) > threshold && std::fabs(s[1]) > threshold &&
                       std::fabs(s[2]) > threshold;
    v_prev = v;
    for (int i = 0; i < 3; ++i) s_prev[i] = s[i];
    u[0] = torque[0];
    u[1] = torque[1];
    u[2] = torque[2];
    u[3] = plant.coefficients().gravity;
    plant.step_inputs(x, u, kVarpi, h);
  }
  // The reaching phase lasted long enough for the check to mean something ...
  EXPECT_GT(checked, 500);
  EXPECT_LT(worst_rate_error, 0.01) << "over " << rate_checked << " samples";
  // ... and the surfaces were reached: afterwards s chatters within a few k h.
  EXPECT_LT(late_max_s, threshold);
}

TEST(AttitudeBackstepping, LyapunovDerivativeIsMinusCE1SquaredMinusKE2Squared) {
  // GIVEN the standard backstepping law with c = 2, k_bs = 1.5
  const TestPlant plant;
  const double c[3] = {2.0, 2.0, 2.0}, kbs[3] = {1.5, 1.5, 1.5};
  const AttitudeBackstepping<double> law(plant.coefficients(), c, kbs);
  const double h = 1e-3;
  double x[12];
  initial_state(x);
  // WHEN flown for 4 s
  double v_prev = 0.0, vdot_prev = 0.0, worst = 0.0;
  double v_start = 0.0;
  for (int step = 0; step < 4000; ++step) {
    const double t = step * h;
    double torque[3];
    const AttitudeErrors<double> e = law.compute(x, kVarpi, target_at(t), torque);
    double v = 0.0, vdot = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double e1 = e.error[i], e2 = e.surface[i];
      v += 0.5 * (e1 * e1 + e2 * e2);
      vdot -= c[i] * e1 * e1 + kbs[i] * e2 * e2;
    }
    if (step == 0) v_start = v;
    // THEN dV/dt over every step equals the trapezoid of -sum(c e1^2 + k_bs e2^2), up to
    // the O(h) effect of holding U over the step
    if (step > 0) {
      const double measured = (v - v_prev) / h, predicted = 0.5 * (vdot + vdot_prev);
      worst = std::fmax(worst, std::fabs(measured - predicted) / (1e-3 + std::fabs(predicted)));
    }
    v_prev = v;
    vdot_prev = vdot;
    double u[4] = {torque[0], torque[1], torque[2], plant.coefficients().gravity};
    plant.step_inputs(x, u, kVarpi, h);
  }
  EXPECT_LT(worst, 0.01);
  // and V has decayed by orders of magnitude (rate >= min(c, k_bs) = 1.5 per unit V)
  EXPECT_LT(v_prev, 1e-4 * v_start);
}

TEST(AttitudeErrors, YawErrorIsTakenModuloTwoPi) {
  // GIVEN a desired yaw of 3.1 rad and a measured yaw of -3.1 rad (0.083 rad apart)
  double x[12] = {};
  x[kPsi] = -3.1;
  AttitudeTarget<double> d{};
  d.angle[2] = 3.1;
  const double c[3] = {1.0, 1.0, 1.0};
  // WHEN the errors are formed THEN the yaw error is the short way round
  const AttitudeErrors<double> e = attitude_errors(x, d, c);
  EXPECT_NEAR(e.error[2], 6.2 - 2.0 * 3.14159265358979323846, 1e-12);
}

TEST(AttitudeDrift, MatchesTheCorrectedModel) {
  // GIVEN body rates and a gyroscopic speed WHEN the drift is formed
  // THEN it is (9) corrected: -a2 varpi x4 in the roll row, +a5 varpi x2 in the pitch row
  const TestPlant plant;
  const ModelCoefficients<double>& m = plant.coefficients();
  double x[12] = {};
  x[kDPhi] = 0.4;
  x[kDTheta] = -0.3;
  x[kDPsi] = 0.2;
  double f[3];
  attitude_drift(m, x, 1500.0, f);
  double dx[12];
  const double zero_u[4] = {0.0, 0.0, 0.0, 0.0};
  plant.derivative(x, zero_u, 1500.0, dx);
  EXPECT_DOUBLE_EQ(f[0], dx[kDPhi]);
  EXPECT_DOUBLE_EQ(f[1], dx[kDTheta]);
  EXPECT_DOUBLE_EQ(f[2], dx[kDPsi]);
  EXPECT_NEAR(f[0], m.a[1] * -0.3 * 0.2 - m.a[2] * 1500.0 * -0.3 - m.a[3] * 0.4, 1e-15);
}

}  // namespace
}  // namespace rotorforge
