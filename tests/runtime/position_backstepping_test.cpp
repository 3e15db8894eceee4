// The position loop (20)-(40) together with the exact desired-attitude inversion: when the
// attitude and thrust realise (41), V6 of (38) decreases as (40) says.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "runtime/desired_attitude.hpp"
#include "runtime/position_backstepping.hpp"
#include "runtime/vehicle.hpp"
#include "tests/runtime/test_plant.hpp"

namespace rotorforge {
namespace {

struct Derivative {
  double v6_dot;       // dV6/dt along the closed loop
  double predicted;    // -(rho1 z7^2 + rho2 s_p1^2 + ... + rho6 s_p3^2), (40)
  double v6;           // V6 of (38)
  bool clamped;
};

// Closed-loop translational accelerations when phi = phi_d, theta = theta_d, psi = psi_r
// and U4 = U4_d, i.e. (9) corrected with the attitude the loop asked for.
Derivative closed_loop(const PositionBackstepping<double>& loop, const ModelCoefficients<double>& m,
                       const double (&rho)[6], const double (&x)[12], const Reference<double>& r,
                       double (&accel)[3]) {
  const PositionLoop<double> p = loop.compute(x, r);
  const DesiredAttitude<double> d = desired_attitude(
      p.virtual_control[0], p.virtual_control[1], p.virtual_control[2], r.yaw, 1.5, 1e-6);
  double v[3];
  virtual_controls(d.roll, d.pitch, d.yaw, d.thrust, v);
  const double drag[3] = {m.a[9], m.a[10], m.a[11]};
  const double bias[3] = {0.0, 0.0, m.gravity};
  Derivative out{0.0, 0.0, 0.0, d.clamped};
  for (int j = 0; j < 3; ++j) {
    const double vel = x[kDX + 2 * j];
    accel[j] = v[j] - drag[j] * vel - bias[j];
    const double z = p.error[j], sp = p.surface[j];
    const double z_dot = r.velocity[j] - vel;
    const double v_odd_dot = r.acceleration[j] + rho[2 * j] * (r.velocity[j] - vel);
    const double sp_dot = v_odd_dot - accel[j];
    out.v6_dot += z * z_dot + sp * sp_dot;
    out.predicted -= rho[2 * j] * z * z + rho[2 * j + 1] * sp * sp;
    out.v6 += 0.5 * (z * z + sp * sp);
  }
  return out;
}

TEST(PositionBackstepping, LyapunovDerivativeMatchesEq40) {
  // GIVEN random states, references and unequal gains rho1..rho6
  const ModelCoefficients<double> m = ModelCoefficients<double>::from(paper_vehicle<double>());
  const double rho[6] = {1.0, 2.0, 1.5, 0.7, 2.5, 3.0};
  const PositionBackstepping<double> loop(m, rho);
  std::mt19937_64 rng(40);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int realised = 0;
  for (int i = 0; i < 2000; ++i) {
    double x[12] = {};
    Reference<double> r{};
    for (int j = 0; j < 3; ++j) {
      x[kX + 2 * j] = 2.0 * u(rng);
      x[kDX + 2 * j] = u(rng);
      r.position[j] = 2.0 * u(rng);
      r.velocity[j] = u(rng);
      r.acceleration[j] = u(rng);
    }
    r.yaw = 3.0 * u(rng);
    // WHEN the attitude realises the inversion of v2, v4, v6 exactly
    double accel[3];
    const Derivative d = closed_loop(loop, m, rho, x, r, accel);
    // (41) cannot be realised when v6 <= 0 (the clamp); (40) is a statement about v6 > 0.
    if (d.clamped) continue;
    ++realised;
    // THEN dV6/dt = -sum rho_odd z^2 - sum rho_even s_p^2
    ASSERT_NEAR(d.v6_dot, d.predicted, 1e-9 * (1.0 + std::fabs(d.predicted))) << i;
  }
  EXPECT_GT(realised, 1000);
}

TEST(PositionBackstepping, ErrorsConvergeExponentiallyOnTheIdealAttitude) {
  // GIVEN a 1 m, 1 m, -1 m offset from a circling, climbing reference
  const ModelCoefficients<double> m = ModelCoefficients<double>::from(paper_vehicle<double>());
  const double rho[6] = {2.0, 2.0, 2.0, 2.0, 2.0, 2.0};
  const PositionBackstepping<double> loop(m, rho);
  double x[12] = {};
  x[kX] = 2.0;
  x[kY] = 1.0;
  x[kZ] = -1.0;
  const auto reference = testing::paper_reference;
  // WHEN the translational dynamics are integrated (RK4) with the ideal attitude for 8 s
  const double h = 1e-3;
  double accel[3];
  const double v_start = closed_loop(loop, m, rho, x, reference(0.0), accel).v6;
  for (int step = 0; step < 8000; ++step) {
    const double t = step * h;
    double k[4][6], xt[12];
    for (int stage = 0; stage < 4; ++stage) {
      const double dt = stage == 0 ? 0.0 : (stage == 3 ? h : 0.5 * h);
      for (int i = 0; i < 12; ++i) xt[i] = x[i];
      if (stage > 0) {
        for (int j = 0; j < 3; ++j) {
          xt[kX + 2 * j] += dt * k[stage - 1][2 * j];
          xt[kDX + 2 * j] += dt * k[stage - 1][2 * j + 1];
        }
      }
      closed_loop(loop, m, rho, xt, reference(t + dt), accel);
      for (int j = 0; j < 3; ++j) {
        k[stage][2 * j] = xt[kDX + 2 * j];
        k[stage][2 * j + 1] = accel[j];
      }
    }
    for (int j = 0; j < 3; ++j) {
      for (int q = 0; q < 2; ++q) {
        const int idx = q == 0 ? kX + 2 * j : kDX + 2 * j;
        x[idx] += h / 6.0 * (k[0][2 * j + q] + 2.0 * k[1][2 * j + q] + 2.0 * k[2][2 * j + q] +
                             k[3][2 * j + q]);
      }
    }
  }
  // THEN V6 decays as exp(-2 rho t), which (40) gives for equal rho
  const double v_end = closed_loop(loop, m, rho, x, reference(8.0), accel).v6;
  EXPECT_LT(v_end, v_start * std::exp(-2.0 * 2.0 * 8.0) * 1.01);
  EXPECT_GT(v_start, 1.0);
}

}  // namespace
}  // namespace rotorforge
