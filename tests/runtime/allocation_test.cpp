// The rotor layout and the prioritised allocation (rotor_geometry.hpp, allocation.hpp):
// the effectiveness matrix against a rigid-body reference, and the allocation's properties
// on random requests for the plus and X frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "runtime/mixer.hpp"

namespace rotorforge {
namespace {

// Thrust and torque of four rotors from first principles: lift kappa_i W_i along +z at
// r_i = (x_i, y_i, 0); torque r x F plus the reaction -s_i tau_i W_i about z.
void rigid_body_wrench(const VehicleParams<double>& p, const double (&w)[4], double (&torque)[3], double& thrust) {
  torque[0] = torque[1] = torque[2] = 0;
  thrust = 0;
  for (int i = 0; i < 4; ++i) {
    const double f[3] = {0, 0, p.rotor_thrust_coefficient[i] * w[i]};
    const double r[3] = {p.rotor_position[i][0], p.rotor_position[i][1], 0};
    torque[0] += r[1] * f[2] - r[2] * f[1];
    torque[1] += r[2] * f[0] - r[0] * f[2];
    torque[2] += r[0] * f[1] - r[1] * f[0] - p.rotor_spin[i] * p.rotor_drag_torque_coefficient[i] * w[i];
    thrust += f[2];
  }
}

class Layouts : public ::testing::TestWithParam<Frame> {
 protected:
  VehicleParams<double> vehicle() const { return with_frame(paper_vehicle<double>(), GetParam()); }
};

TEST_P(Layouts, ForwardMapEqualsTheRigidBodyWrench) {
  // GIVEN random rotor speeds WHEN mixed THEN U is the rigid body's torque / J and thrust / m
  const VehicleParams<double> p = vehicle();
  const Mixer<double> mixer(p, INFINITY);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> speed(0.0, 2500.0);
  for (int n = 0; n < 2000; ++n) {
    double w[4];
    for (double& wi : w) wi = speed(rng) * speed(rng);
    double u[4], torque[3], thrust;
    mixer.to_inputs(w, u);
    rigid_body_wrench(p, w, torque, thrust);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(u[a] * p.inertia[a], torque[a], 1e-9 * (1 + std::fabs(torque[a])));
    EXPECT_NEAR(u[3] * p.mass, thrust, 1e-9 * thrust);
  }
}

TEST(Layouts, PlusFrameIsEquationTenCorrected) {
  // GIVEN the paper's plus frame THEN U1..U4 are (10) with ERRATA items 6-7
  const VehicleParams<double> p = paper_vehicle<double>();
  const Mixer<double> mixer(p, INFINITY);
  const double w[4] = {1.1e6, 1.3e6, 1.7e6, 1.9e6};
  double u[4];
  mixer.to_inputs(w, u);
  const double lk = p.arm_length * p.thrust_coefficient;
  EXPECT_NEAR(u[0], lk * (w[3] - w[1]) / p.inertia[0], 1e-12);
  EXPECT_NEAR(u[1], lk * (w[2] - w[0]) / p.inertia[1], 1e-12);
  EXPECT_NEAR(u[2], p.drag_torque_coefficient * (w[1] + w[3] - w[0] - w[2]) / p.inertia[2], 1e-12);
  EXPECT_NEAR(u[3], p.thrust_coefficient * (w[0] + w[1] + w[2] + w[3]) / p.mass, 1e-12);
  EXPECT_NEAR(mixer.gyro_speed(w), std::sqrt(w[0]) - std::sqrt(w[1]) + std::sqrt(w[2]) - std::sqrt(w[3]), 1e-9);
}

TEST(Layouts, DegenerateLayoutIsInvalid) {
  // GIVEN all four rotors on the x axis THEN no roll torque exists and the layout is invalid
  VehicleParams<double> p = paper_vehicle<double>();
  for (int i = 0; i < 4; ++i) p.rotor_position[i][1] = 0;
  EXPECT_FALSE(rotor_effectiveness(p).valid);
  EXPECT_TRUE(rotor_effectiveness(paper_vehicle<double>()).valid);
}

struct Errors {
  double roll_pitch, thrust, yaw;
};

Errors errors_of(const Mixer<double>& m, const double (&u)[4], const double (&w)[4]) {
  double got[4];
  m.to_inputs(w, got);
  return {std::hypot(got[0] - u[0], got[1] - u[1]), std::fabs(got[3] - u[3]), std::fabs(got[2] - u[2])};
}

TEST_P(Layouts, AllocationPropertiesOnRandomRequests) {
  const VehicleParams<double> p = vehicle();
  const double max_speed = 1924.0, min_speed = 200.0;
  const Mixer<double> mixer(p, max_speed, min_speed);
  const double lo = min_speed * min_speed, hi = max_speed * max_speed;
  std::mt19937 rng(11);
  // Requests from inside the authority to far beyond it, on every axis.
  std::uniform_real_distribution<double> torque(-4.0, 4.0), yaw(-1.0, 1.0), thrust(-5.0, 40.0);
  int saturated = 0, rp_reduced = 0;
  for (int n = 0; n < 20000; ++n) {
    const double scale = n % 4 == 0 ? 0.05 : 1.0;  // a quarter of small, mostly feasible requests
    const double u[4] = {scale * torque(rng), scale * torque(rng), scale * yaw(rng), n % 4 == 0 ? 9.81 : thrust(rng)};
    double req[4], w[4];
    const AllocationResult r = mixer.allocate(u, req, w);
    // 1. The applied W is always within the limits.
    for (int i = 0; i < 4; ++i) {
      ASSERT_GE(w[i], lo);
      ASSERT_LE(w[i], hi);
    }
    bool outside = false;
    for (int i = 0; i < 4; ++i) outside |= !(req[i] >= lo && req[i] <= hi);
    ASSERT_EQ(r.outside, outside);
    if (!outside) {
      // 2. A feasible request is returned unchanged.
      for (int i = 0; i < 4; ++i) ASSERT_EQ(w[i], req[i]);
      continue;
    }
    ++saturated;
    rp_reduced += r.roll_pitch_reduced;
    // 3. Never worse than clipping each rotor on its own, in the order of priority.
    double clip[4];
    for (int i = 0; i < 4; ++i) clip[i] = std::min(hi, std::max(lo, req[i]));
    const Errors mine = errors_of(mixer, u, w), theirs = errors_of(mixer, u, clip);
    const double tol = 1e-9 * (1 + std::fabs(u[0]) + std::fabs(u[1]));
    ASSERT_LE(mine.roll_pitch, theirs.roll_pitch + tol) << "request " << u[0] << " " << u[1] << " " << u[2] << " " << u[3];
    if (!r.roll_pitch_reduced) {
      ASSERT_LE(mine.roll_pitch, tol);
    }
    // 4. Thrust is kept whenever roll, pitch and thrust fit without yaw; yaw is given up first.
    if (!r.thrust_adjusted) {
      ASSERT_LE(mine.thrust, 1e-9 * (1 + std::fabs(u[3])));
    }
    if (!r.roll_pitch_reduced && !r.thrust_adjusted) {
      EXPECT_TRUE(r.yaw_reduced);
    }
    // 5. No torque request turns into thrust: the delivered thrust is the collective nearest
    //    the request that keeps the delivered roll/pitch with no yaw; one step further along
    //    the collective towards the request breaks a limit.
    if (r.thrust_adjusted) {
      double got[4];
      mixer.to_inputs(w, got);
      const auto& bi = mixer.effectiveness().b_inv;
      const double step = (u[3] > got[3] ? 1.0 : -1.0) * 1e-3;  // m/s^2
      bool breaks = false;
      for (int i = 0; i < 4; ++i) {
        const double w0 = bi[i][0] * got[0] + bi[i][1] * got[1] + bi[i][3] * got[3];
        ASSERT_GE(w0, lo - 1e-6 * hi);
        ASSERT_LE(w0, hi + 1e-6 * hi);
        const double moved = w0 + bi[i][3] * step;
        breaks |= moved > hi + 1e-9 * hi || moved < lo - 1e-9 * hi;
      }
      ASSERT_TRUE(breaks) << "the collective could have come closer to the request";
    }
  }
  EXPECT_GT(saturated, 5000);
  EXPECT_GT(rp_reduced, 1000);
}

TEST_P(Layouts, WithoutAnUpperLimitOnlyTheLowerLimitBindsTheCollectiveAndTheYaw) {
  // GIVEN rotors with a lower limit and none above WHEN requests leave the limits THEN the
  // allocation is its three steps with only the lower bounds: roll and pitch kept, the
  // collective raised to the highest (lo - d_i) / e_i, as much yaw as no rotor below lo
  // allows; bit for bit (the bounds the infinite upper limit gives never bind).
  const VehicleParams<double> p = vehicle();
  const double lo = 200.0 * 200.0;
  const Mixer<double> mixer(p, INFINITY, 200.0);
  const RotorEffectiveness<double>& e = mixer.effectiveness();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> torque(-40.0, 40.0), thrust(-5.0, 30.0);
  int outside = 0;
  for (int n = 0; n < 5000; ++n) {
    const double u[4] = {torque(rng), torque(rng), torque(rng), thrust(rng)};
    double requested[4], applied[4];
    const AllocationResult res = mixer.allocate(u, requested, applied);
    if (!res.outside) continue;
    ++outside;
    EXPECT_FALSE(res.roll_pitch_reduced);
    double d[4], mu_lo = -INFINITY;
    for (int i = 0; i < 4; ++i) {
      d[i] = e.b_inv[i][0] * u[0] + e.b_inv[i][1] * u[1];
      mu_lo = std::max(mu_lo, (lo - d[i]) / e.b_inv[i][3]);
    }
    const double mu = u[3] < mu_lo ? mu_lo : u[3];
    double w[4], wy[4], lambda = 1.0;
    for (int i = 0; i < 4; ++i) {
      w[i] = d[i] + mu * e.b_inv[i][3];
      wy[i] = e.b_inv[i][2] * u[2];
      if (wy[i] < 0) lambda = std::min(lambda, (lo - w[i]) / wy[i]);
    }
    if (!(lambda > 0)) lambda = 0;
    EXPECT_EQ(res.thrust_adjusted, mu != u[3]);
    EXPECT_EQ(res.yaw_reduced, lambda < 1);
    for (int i = 0; i < 4; ++i) {
      const double v = w[i] + lambda * wy[i];
      EXPECT_EQ(applied[i], v >= lo ? v : lo) << "rotor " << i;
    }
  }
  EXPECT_GT(outside, 1000);
}

TEST_P(Layouts, FeasibleRollPitchPolygonHasTheFrameShape) {
  // GIVEN the limits WHEN the polygon is built THEN the plus frame gives a square (the pairs are
  // independent), the X frame a square turned by 45 degrees, each symmetric about 0.
  const Mixer<double> mixer(vehicle(), 1924.0);
  const PrioritisedAllocation<double>& a = mixer.allocation();
  ASSERT_EQ(a.vertex_count(), 4);
  double sum_r = 0, sum_p = 0;
  for (int v = 0; v < 4; ++v) {
    sum_r += a.vertex(v)[0];
    sum_p += a.vertex(v)[1];
  }
  EXPECT_NEAR(sum_r, 0, 1e-9);
  EXPECT_NEAR(sum_p, 0, 1e-9);
  // The largest pure roll input: the full range split across the roll pair (plus) or all four.
  const VehicleParams<double> p = vehicle();
  const double range = 1924.0 * 1924.0;
  const double pure_roll = GetParam() == Frame::kPlus ? p.arm_length * p.thrust_coefficient * range / p.inertia[0]
                                                      : 2 * p.arm_length / std::sqrt(2.0) * p.thrust_coefficient * range / p.inertia[0];
  const double u[4] = {100.0, 0, 0, p.thrust_coefficient * 2 * range / p.mass};
  double req[4], w[4];
  const AllocationResult r = mixer.allocate(u, req, w);
  EXPECT_TRUE(r.roll_pitch_reduced);
  double got[4];
  mixer.to_inputs(w, got);
  EXPECT_NEAR(got[0], pure_roll, 1e-9 * pure_roll);
  EXPECT_NEAR(got[1], 0.0, 1e-9 * pure_roll);
}

INSTANTIATE_TEST_SUITE_P(PlusAndX, Layouts, ::testing::Values(Frame::kPlus, Frame::kX),
                         [](const ::testing::TestParamInfo<Frame>& i) { return i.param == Frame::kPlus ? "plus" : "x"; });

TEST(Allocation, FloatKeepsTheLimits) {
  const Mixer<float> mixer(paper_vehicle<float>(), 1924.0f, 0.0f);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> torque(-4.0f, 4.0f), thrust(-5.0f, 40.0f);
  for (int n = 0; n < 5000; ++n) {
    const float u[4] = {torque(rng), torque(rng), 0.2f * torque(rng), thrust(rng)};
    float req[4], w[4];
    mixer.allocate(u, req, w);
    for (float wi : w) {
      ASSERT_GE(wi, 0.0f);
      ASSERT_LE(wi, 1924.0f * 1924.0f);
    }
  }
}

}  // namespace
}  // namespace rotorforge
