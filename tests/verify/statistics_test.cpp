// Wilson interval and percentiles against values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "design/verify/statistics.hpp"

namespace rotorforge::verify {
namespace {

TEST(Wilson, MatchesTheTextbookValues) {
  // 95 of 100: Wilson gives [0.8882, 0.9785] (Newcombe 1998, method 3, to 4 digits).
  const auto w = wilson_interval(95, 100);
  EXPECT_NEAR(w[0], 0.8882, 5e-5);
  EXPECT_NEAR(w[1], 0.9785, 5e-5);
}

TEST(Wilson, AllPassedStillLeavesRoomBelowOne) {
  // 10 of 10: the normal approximation collapses to [1, 1]; Wilson's lower bound is
  // n / (n + z^2) = 10 / 13.8415 = 0.7225.
  const auto w = wilson_interval(10, 10);
  EXPECT_NEAR(w[0], 10.0 / (10.0 + 1.959963984540054 * 1.959963984540054), 1e-12);
  EXPECT_DOUBLE_EQ(w[1], 1.0);
  const auto z = wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(z[0], 0.0);
  EXPECT_NEAR(z[1], 1.0 - w[0], 1e-12);
}

TEST(Percentile, NearestRank) {
  const std::vector<double> v = {5, 1, 4, 2, 3};
  EXPECT_EQ(percentile(v, 50), 3);
  EXPECT_EQ(percentile(v, 100), 5);
  EXPECT_EQ(percentile(v, 0), 1);
  EXPECT_EQ(percentile(v, 81), 5);  // ceil(0.81 * 5) = 5
  EXPECT_EQ(percentile(v, 80), 4);
  EXPECT_TRUE(std::isnan(percentile({}, 50)));
}

}  // namespace
}  // namespace rotorforge::verify
