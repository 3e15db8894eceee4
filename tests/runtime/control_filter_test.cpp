// The optional b/(s+b) filter on U1..U3 (Section V, Fig. 5(b)).
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/control_filter.hpp"

namespace rotorforge {
namespace {

TEST(ControlFilter, StepResponseIsTheExactFirstOrderResponse) {
  // GIVEN the paper's 8/(s+8) at h = 1 ms, started at 0
  const double b = 8.0, h = 1e-3;
  ControlFilter<double, 3> f(b, h);
  double u[3] = {0.0, 0.0, 0.0};
  f.update(u);
  // WHEN unit steps of different sizes are held
  // THEN after k samples each channel equals size (1 - exp(-b k h)) to round-off
  for (int k = 1; k <= 500; ++k) {
    double v[3] = {1.0, -2.0, 0.5};
    f.update(v);
    const double expected = 1.0 - std::exp(-b * k * h);
    EXPECT_NEAR(v[0], expected, 1e-12);
    EXPECT_NEAR(v[1], -2.0 * expected, 1e-12);
    EXPECT_NEAR(v[2], 0.5 * expected, 1e-12);
  }
}

TEST(ControlFilter, DcGainIsOneAndStartIsTransientFree) {
  ControlFilter<double, 3> f(8.0, 1e-3);
  // GIVEN a fresh filter WHEN the first input is 0.3 THEN the output is 0.3 at once
  double u[3] = {0.3, 0.3, 0.3};
  f.update(u);
  EXPECT_EQ(u[0], 0.3);
  // WHEN a constant is held long THEN the output equals it
  for (int k = 0; k < 5000; ++k) {
    double v[3] = {1.5, 1.5, 1.5};
    f.update(v);
    u[0] = v[0];
  }
  EXPECT_NEAR(u[0], 1.5, 1e-12);
  // WHEN reset THEN the next input passes straight through again
  f.reset();
  double w[3] = {-4.0, 0.0, 2.0};
  f.update(w);
  EXPECT_EQ(w[0], -4.0);
  EXPECT_EQ(w[2], 2.0);
}

TEST(ControlFilter, NonPositiveBandwidthPassesThrough) {
  ControlFilter<double, 3> f(0.0, 1e-3);
  EXPECT_EQ(f.pole(), 0.0);
  double u[3] = {0.0, 0.0, 0.0};
  f.update(u);
  double v[3] = {1.0, 2.0, 3.0};
  f.update(v);
  EXPECT_EQ(v[1], 2.0);
}

}  // namespace
}  // namespace rotorforge
