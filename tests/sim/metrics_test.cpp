// The metrics of a run, computed from hand-made samples whose answers are known.
#include <gtest/gtest.h>

#include <cmath>

#include "design/sim/metrics.hpp"
#include "design/sim/metrics_json.hpp"

namespace rotorforge::sim {
namespace {

Reference<double> hover_reference() {
  Reference<double> r{};
  return r;
}

Command<double> command(std::uint32_t status = kStatusOk, double u1 = 0.0) {
  Command<double> c{};
  c.u[0] = u1;
  c.status = status;
  return c;
}

TEST(Metrics, WindowErrorsCountOnlySamplesInsideTheWindow) {
  MetricsAccumulator acc({1.0, 2.0}, {});
  const Reference<double> r = hover_reference();
  model::State x{};
  // Outside the window the error is 10 m; inside, 3 m along x and 4 m along y (|e| = 5 m).
  for (int k = 0; k <= 300; ++k) {
    const double t = 0.01 * k;
    x.fill(0.0);
    if (t >= 1.0 - 1e-12 && t <= 2.0 + 1e-12) {
      x[kX] = 3.0;
      x[kY] = 4.0;
    } else {
      x[kZ] = 10.0;
    }
    acc.on_control_step(t, 0.01, x, r, command());
  }
  Metrics m;
  acc.finish(m, x, r);
  EXPECT_NEAR(m.rms_position_error, 5.0, 1e-12);
  EXPECT_NEAR(m.max_position_error, 5.0, 1e-12);
  EXPECT_NEAR(m.final_position_error, 10.0, 1e-12);
  EXPECT_NEAR(m.rms_yaw_error, 0.0, 1e-15);
  EXPECT_EQ(m.control_steps, 301);
}

TEST(Metrics, YawErrorIsWrappedSoAFullTurnIsNoError) {
  MetricsAccumulator acc({0.0, 1.0}, {});
  Reference<double> r = hover_reference();
  r.yaw = M_PI - 0.01;
  model::State x{};
  x[kPsi] = -M_PI + 0.01;  // 0.02 rad away across the +-pi seam, not 2 pi - 0.02
  for (int k = 0; k <= 10; ++k) acc.on_control_step(0.1 * k, 0.1, x, r, command());
  Metrics m;
  acc.finish(m, x, r);
  EXPECT_NEAR(m.rms_yaw_error, 0.02, 1e-12);
}

TEST(Metrics, YawTargetErrorIsMeasuredAgainstTheTrackedTargetNotTheReference) {
  MetricsAccumulator acc({0.0, 1.0}, {});
  Reference<double> r = hover_reference();
  r.yaw = 1.0;  // far from the vehicle: the governor holds the target back
  model::State x{};
  x[kPsi] = 0.3;
  x[kX] = 0.2;
  for (int k = 0; k <= 10; ++k) acc.on_control_step(0.1 * k, 0.1, x, r, command(), 0.25);
  Metrics m;
  acc.finish(m, x, r);
  EXPECT_NEAR(m.rms_yaw_error, 0.7, 1e-12);
  EXPECT_NEAR(m.rms_yaw_target_error, 0.05, 1e-12);
  // 11 samples of dt = 0.1 inside the window.
  EXPECT_NEAR(m.yaw_target_ise, 11 * 0.1 * 0.05 * 0.05, 1e-12);
  EXPECT_NEAR(m.position_ise, 11 * 0.1 * 0.04, 1e-12);
  // Without a target (NaN) the reference is the target.
  MetricsAccumulator plain({0.0, 1.0}, {});
  for (int k = 0; k <= 10; ++k) plain.on_control_step(0.1 * k, 0.1, x, r, command());
  Metrics p;
  plain.finish(p, x, r);
  EXPECT_NEAR(p.rms_yaw_target_error, 0.7, 1e-12);
}

TEST(Metrics, StatusBitsAreCountedAsFractionsOfTheControlSteps) {
  MetricsAccumulator acc({0.0, 10.0}, {});
  const Reference<double> r = hover_reference();
  const model::State x{};
  for (int k = 0; k < 10; ++k) {
    std::uint32_t s = kStatusOk;
    if (k < 5) s |= kStatusRotorSaturated;
    if (k < 2) s |= kStatusAttitudeClamped;
    if (k == 3) s |= kStatusNonFiniteInput;
    if (k >= 7) s |= kStatusSingularAttitude;
    acc.on_control_step(k, 1.0, x, r, command(s));
  }
  Metrics m;
  acc.finish(m, x, r);
  EXPECT_DOUBLE_EQ(m.saturation_fraction, 0.5);
  EXPECT_DOUBLE_EQ(m.clamp_fraction, 0.2);
  EXPECT_DOUBLE_EQ(m.nonfinite_input_fraction, 0.1);
  EXPECT_DOUBLE_EQ(m.singular_attitude_fraction, 0.3);
  const nlohmann::json j = to_json(m);
  EXPECT_DOUBLE_EQ(j["nonfinite_input_fraction"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(j["singular_attitude_fraction"].get<double>(), 0.3);
}

TEST(Metrics, TotalVariationSumsTheStepsOfEachInput) {
  MetricsAccumulator acc({0.0, 10.0}, {});
  const Reference<double> r = hover_reference();
  const model::State x{};
  const double u1[] = {1.0, 3.0, 2.0, 2.0, 5.0};  // |2| + |1| + 0 + |3| = 6
  for (int k = 0; k < 5; ++k) acc.on_control_step(k, 1.0, x, r, command(kStatusOk, u1[k]));
  Metrics m;
  acc.finish(m, x, r);
  EXPECT_DOUBLE_EQ(m.total_variation[0], 6.0);
  EXPECT_DOUBLE_EQ(m.total_variation[1], 0.0);
}

TEST(Metrics, ANonFiniteAttitudeMakesThePeakTiltUnknownNotTheLastFiniteValue) {
  MetricsAccumulator acc({0.0, 10.0}, {});
  const Reference<double> r = hover_reference();
  model::State x{};
  x[kPhi] = 0.3;
  acc.on_control_step(0.0, 1.0, x, r, command());
  x[kTheta] = NAN;
  acc.on_control_step(1.0, 1.0, x, r, command());
  Metrics m;
  acc.finish(m, x, r);
  EXPECT_TRUE(std::isnan(m.max_tilt));
  EXPECT_TRUE(to_json(m)["max_tilt"].is_null());
}

TEST(Metrics, PeakTiltIsTheLargestRollOrPitch) {
  MetricsAccumulator acc({0.0, 10.0}, {});
  const Reference<double> r = hover_reference();
  model::State x{};
  x[kPhi] = -0.4;
  acc.on_control_step(0.0, 1.0, x, r, command());
  x[kPhi] = 0.1;
  x[kTheta] = 0.25;
  acc.on_control_step(1.0, 1.0, x, r, command());
  Metrics m;
  acc.finish(m, x, r);
  EXPECT_DOUBLE_EQ(m.max_tilt, 0.4);
}

TEST(Metrics, ARunThatEndsBeforeTheFaultErrorWindowHasNoFaultErrorRatherThanZero) {
  MetricsAccumulator acc({0.0, 5.0}, {1.0});
  const Reference<double> r = hover_reference();
  const model::State x{};
  for (int k = 0; k < 50; ++k) acc.on_fault_sample(0.1 * k, k >= 10 ? 1.0 : 0.0, 0.0);  // t < 10 s
  Metrics m;
  acc.finish(m, x, r);
  ASSERT_TRUE(m.has_fault_estimate);
  EXPECT_TRUE(std::isnan(m.fault_rms_error));
  EXPECT_TRUE(std::isnan(m.fault_max_error));
  const nlohmann::json j = to_json(m);
  EXPECT_TRUE(j["fault_rms_error"].is_null());
  EXPECT_TRUE(j["fault_max_error"].is_null());
}

TEST(Metrics, FaultErrorAndSettlingOfAStepEstimatedWithALag) {
  MetricsAccumulator acc({0.0, 20.0}, {2.0});
  const Reference<double> r = hover_reference();
  const model::State x{};
  // A unit fault from t = 2 s; the estimate reaches it (and stays) at t = 3.5 s.
  for (int k = 0; k <= 2000; ++k) {
    const double t = 0.01 * k;
    const double f = t >= 2.0 ? 1.0 : 0.0;
    const double f_hat = t >= 3.5 - 1e-9 ? 1.0 : 0.0;
    acc.on_fault_sample(t, f, f_hat);
  }
  Metrics m;
  acc.finish(m, x, r);
  EXPECT_NEAR(m.fault_rms_error, 0.0, 1e-15);  // from t = 10 s on the estimate is exact
  ASSERT_EQ(m.fault_settling_times.size(), 1u);
  EXPECT_NEAR(m.fault_settling_times[0], 1.49, 0.011);
}

}  // namespace
}  // namespace rotorforge::sim
