// The runtime fault observer on the linear take-off model (58)-(60): law (49) estimates the
// constant faults of Fig. 9 and fails on the sine of Fig. 10; the fast PI law tracks the sine.
#include "runtime/fault_observer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <unsupported/Eigen/MatrixFunctions>

#include "design/lmi/builtin_models.hpp"
#include "design/lmi/design_observer.hpp"
#include "tests/observer/takeoff_simulation.hpp"

namespace rotorforge {
namespace {

using observer::Law;
using testing::TakeoffObserver;

constexpr double kDt = 1e-3;  // 1 kHz

observer::ObserverDesign takeoff_design(Law law) {
  observer::ObserverProblem p = observer::takeoff_problem();
  p.law = law;
  return observer::design_observer(p);
}

// The designed take-off observer with `law` at 1 kHz on the step faults of Fig. 9 (1 -> 1.5
// at 7 s, 1.5 -> 0.5 after 20 s): the estimate has settled before each change and at the end,
// and it did have to move (just after the step the error is about the step size).
void expect_settles_on_the_step_schedule(Law law) {
  const auto d = takeoff_design(law);
  TakeoffObserver obs;
  ASSERT_TRUE(testing::configure_from(obs, d, kDt));
  const auto run = testing::run_takeoff(obs, d.problem.A, testing::step_fault, 30.0, kDt);
  EXPECT_LT(run.error_before(7.0), 1e-3);
  EXPECT_LT(run.error_before(20.0), 1e-3);
  EXPECT_LT(run.error_before(30.0), 1e-3);
  EXPECT_GT(run.error_before(7.01), 0.4);
}

TEST(FaultObserver, AdaptiveLawConvergesOnTheStepFaultSchedule) {
  expect_settles_on_the_step_schedule(Law::adaptive);
}

TEST(FaultObserver, AdaptiveLawFailsOnASineFaultAndTheFastLawTracksIt) {
  const auto adaptive = takeoff_design(Law::adaptive);
  const auto fast = takeoff_design(Law::fast);
  TakeoffObserver a, f;
  ASSERT_TRUE(testing::configure_from(a, adaptive, kDt));
  ASSERT_TRUE(testing::configure_from(f, fast, kDt));
  const double rms_adaptive =
      testing::run_takeoff(a, adaptive.problem.A, testing::sine_fault, 30.0, kDt)
          .rms_error_after(10.0);
  const double rms_fast =
      testing::run_takeoff(f, fast.problem.A, testing::sine_fault, 30.0, kDt).rms_error_after(10.0);
  // The sine's own RMS is 1.5 / sqrt(2) = 1.06: (49) misses about half of it or more.
  EXPECT_GT(rms_adaptive, 0.5);
  EXPECT_LT(3.0 * rms_fast, rms_adaptive);
  RecordProperty("rms_adaptive", std::to_string(rms_adaptive));
  RecordProperty("rms_fast", std::to_string(rms_fast));
}

TEST(FaultObserver, FastLawAlsoEstimatesConstantFaults) {
  expect_settles_on_the_step_schedule(Law::fast);
}

// Two steps (the first with the measurement held, the second with it extrapolated from two
// samples) equal the exact maps of the same observer ODE, computed by Eigen's matrix
// exponential of the augmented system, to rounding: the discretisation is exact, at 1 kHz
// and at a sample period (50 ms) where one RK4 step would be off by (h lambda)^5 / 5! ~ 1e-3.
class ExactSteps : public ::testing::TestWithParam<double> {};

TEST_P(ExactSteps, MatchTheExactMapsOfTheObserverOde) {
  const double dt = GetParam();
  const auto d = takeoff_design(Law::fast);
  TakeoffObserver obs;
  ASSERT_TRUE(testing::configure_from(obs, d, dt));
  const double x0[2] = {0.3, -0.2}, f0[1] = {0.7};
  obs.reset(x0, f0);
  // y moves as in the climb: dz/dt = 0.4 m/s, d2z/dt2 = 1.5 m/s^2.
  const double y0[2] = {0.1, 0.4}, y1[2] = {0.1 + 0.4 * dt, 0.4 + 1.5 * dt}, u[1] = {0.5};
  obs.update(y0, u);
  obs.update(y1, u);
  obs.update(y1, u);  // reports the estimate at t_2
  // The same ODE with Eigen: z = [x^; phi], dz/dt = Ac z + Bc w, w = [u; y(t)], and the
  // measurement's slope as two more states: d[w; w']/dt = [w'; 0].
  const auto& p = d.problem;
  const Eigen::MatrixXd kp = d.gamma_f(), ki = p.sigma * d.gamma_f();
  const Eigen::MatrixXd lp = d.L + p.E * kp;
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(9, 9);
  m.block(0, 0, 2, 2) = p.A - lp * p.C;
  m.block(0, 2, 2, 1) = p.E;
  m.block(2, 0, 1, 2) = -ki * p.C;
  m.block(0, 3, 2, 1) = p.B;
  m.block(0, 4, 2, 2) = lp;
  m.block(2, 4, 1, 2) = ki;
  m.block(3, 6, 3, 3) = Eigen::Matrix3d::Identity();
  const Eigen::MatrixXd phi = (m * dt).exp();
  auto step = [&](const Eigen::VectorXd& z, const double* y, const double* slope) {
    Eigen::VectorXd s(9);
    s << z, u[0], y[0], y[1], 0.0, slope[0], slope[1];
    return Eigen::VectorXd((phi * s).head(3));
  };
  const Eigen::Vector2d ey0 = p.C * Eigen::Vector2d(x0[0], x0[1]) - Eigen::Vector2d(y0[0], y0[1]);
  Eigen::VectorXd z0(3);
  z0 << x0[0], x0[1], f0[0] + (kp * ey0)(0);
  const double no_slope[2] = {0.0, 0.0};
  const double slope[2] = {(y1[0] - y0[0]) / dt, (y1[1] - y0[1]) / dt};
  const Eigen::VectorXd z2 = step(step(z0, y0, no_slope), y1, slope);
  const double bound = 1e-13;
  EXPECT_NEAR(obs.state_estimate()[0], z2(0), bound);
  EXPECT_NEAR(obs.state_estimate()[1], z2(1), bound);
  const Eigen::Vector2d ey2 = p.C * z2.head(2) - Eigen::Vector2d(y1[0], y1[1]);
  EXPECT_NEAR(obs.fault_estimate()[0], z2(2) - (kp * ey2)(0), bound * (1.0 + kp.norm()));
}

INSTANTIATE_TEST_SUITE_P(FaultObserver, ExactSteps, ::testing::Values(1e-3, 5e-2));

TEST(FaultObserver, FirstUpdateReportsTheInitialFaultEstimate) {
  const auto d = takeoff_design(Law::fast);
  TakeoffObserver obs;
  ASSERT_TRUE(testing::configure_from(obs, d, kDt));
  const double x0[2] = {0.0, 0.0}, f0[1] = {0.25};
  obs.reset(x0, f0);
  const double y[2] = {1.0, 2.0}, u[1] = {0.0};  // a large output error at t_0
  obs.update(y, u);
  EXPECT_DOUBLE_EQ(obs.fault_estimate()[0], 0.25);  // f^(0) of the integrated fast law
}

TEST(FaultObserver, FloatInstanceFollowsTheDoubleOne) {
  const auto d = takeoff_design(Law::adaptive);
  TakeoffObserver od;
  FaultObserver<float, 2, 1, 2, 1> of;
  ASSERT_TRUE(testing::configure_from(od, d, kDt));
  ASSERT_TRUE((testing::configure_from<FaultObserver<float, 2, 1, 2, 1>, float>(of, d, kDt)));
  const auto rd = testing::run_takeoff(od, d.problem.A, testing::step_fault, 30.0, kDt);
  const auto rf = testing::run_takeoff(of, d.problem.A, testing::step_fault, 30.0, kDt);
  double worst = 0.0;
  for (std::size_t i = 0; i < rd.f_hat.size(); ++i)
    worst = std::max(worst, std::abs(rd.f_hat[i] - rf.f_hat[i]));
  // The float observer carries the climb's altitude (about 350 m after 30 s) and speed
  // (about 45 m/s) to 24 bits, 3e-5 m and 4e-6 m/s: the estimate drifts by about 1e-3.
  EXPECT_LT(worst, 5e-3);
}

TEST(FaultObserver, NonFiniteMeasurementIsIgnored) {
  const auto d = takeoff_design(Law::adaptive);
  TakeoffObserver obs;
  ASSERT_TRUE(testing::configure_from(obs, d, kDt));
  const double y[2] = {0.1, 0.2}, u[1] = {0.5};
  obs.update(y, u);
  const double f_before = obs.fault_estimate()[0], x_before = obs.state_estimate()[1];
  const double bad[2] = {std::numeric_limits<double>::quiet_NaN(), 0.2};
  obs.update(bad, u);
  EXPECT_EQ(obs.fault_estimate()[0], f_before);
  EXPECT_EQ(obs.state_estimate()[1], x_before);
  obs.update(y, u);
  EXPECT_TRUE(std::isfinite(obs.fault_estimate()[0]));
}

// Finite but extreme samples (any magnitude up to the largest double, in any pair) never
// latch the observer: the estimate stays finite and within the fault limit, and once normal
// samples return it converges again by itself, without reset().
TEST(FaultObserver, ExtremeSamplesNeverLatchTheObserver) {
  const auto d = takeoff_design(Law::fast);
  for (const double magnitude : {1e3, 1e5, 1e7, 1e30, 1e206, 1e300, 1.7e308}) {
    for (const double sign : {1.0, -1.0}) {
      TakeoffObserver obs;
      ASSERT_TRUE(testing::configure_from(obs, d, kDt));
      const double u[1] = {0.5};
      double x[2] = {0.0, 0.0};
      const double fault = 1.0;
      bool reported = false;
      // the climb of run_takeoff by Euler steps; two extreme samples at k = 1000, 1001
      for (int k = 0; k < 20000; ++k) {
        double y[2] = {x[0], x[1]};
        if (k == 1000) y[1] = sign * magnitude;
        if (k == 1001) y[0] = -sign * magnitude;
        obs.update(y, u);
        reported = reported || obs.status() != kObserverOk;
        ASSERT_TRUE(std::isfinite(obs.fault_estimate()[0])) << magnitude << " at " << k;
        ASSERT_LE(std::abs(obs.fault_estimate()[0]), obs.fault_limit());
        x[0] += kDt * x[1];
        x[1] += kDt * (u[0] + fault - 0.005 * x[1]);
      }
      EXPECT_NEAR(obs.fault_estimate()[0], fault, 1e-2) << magnitude << " sign " << sign;
      if (magnitude > obs.sample_limit()) {
        EXPECT_TRUE(reported) << magnitude;
      }
    }
  }
}

TEST(FaultObserver, ARunawayStateRestartsTheObserverAndSaysSo) {
  const auto d = takeoff_design(Law::adaptive);
  TakeoffObserver obs;
  ASSERT_TRUE(testing::configure_from(obs, d, kDt));
  ASSERT_TRUE(obs.set_limits(1e6, 10.0, 5.0));
  const double u[1] = {0.0};
  const double y[2] = {8.0, 0.0};  // accepted (below 1e6), the state follows it past 10
  int restarts_seen = 0;
  for (int k = 0; k < 5000; ++k) {
    obs.update(y, u);
    if (obs.status() & kObserverRestarted) ++restarts_seen;
    ASSERT_LE(std::abs(obs.state_estimate()[0]), 10.0 + 1e-9);
  }
  EXPECT_EQ(restarts_seen, 0);  // 8 m is within the limit
  const double far[2] = {50.0, 0.0};  // the estimate must follow it past 10: it restarts
  for (int k = 0; k < 2000; ++k) {
    obs.update(far, u);
    ASSERT_LE(std::abs(obs.state_estimate()[0]), 10.0 + 1e-9);
    ASSERT_LE(std::abs(obs.fault_estimate()[0]), 5.0);
  }
  EXPECT_GE(obs.restarts(), 1u);
  EXPECT_FALSE(obs.set_limits(0.0, 1.0, 1.0));
  EXPECT_FALSE(obs.set_limits(1.0, std::numeric_limits<double>::infinity(), 1.0));
  EXPECT_EQ(obs.state_limit(), 10.0);
}

TEST(FaultObserver, ConfigureRejectsABadSamplePeriodOrSigma) {
  const auto d = takeoff_design(Law::fast);
  TakeoffObserver obs;
  EXPECT_FALSE(testing::configure_from(obs, d, 0.0));
  EXPECT_FALSE(obs.configured());
  observer::ObserverDesign no_sigma = d;
  no_sigma.problem.sigma = 0.0;
  EXPECT_FALSE(testing::configure_from(obs, no_sigma, kDt));
  // An unconfigured observer ignores updates.
  const double y[2] = {1.0, 1.0}, u[1] = {1.0};
  obs.update(y, u);
  EXPECT_EQ(obs.fault_estimate()[0], 0.0);
}

}  // namespace
}  // namespace rotorforge
