// The counter streams behind every draw: a number depends only on (seed, draw, stream,
// position), different streams differ, and the mapping to uniforms and normals is sane.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "design/sim/counter_rng.hpp"

namespace rotorforge::sim {
namespace {

TEST(CounterStream, SameCountersGiveTheSameNumbersWhateverWasDrawnElsewhere) {
  CounterStream a(7, 42, 3);
  std::vector<std::uint64_t> first;
  for (int i = 0; i < 10; ++i) first.push_back(a.next_u64());
  // Other streams drawn in between change nothing.
  CounterStream other(7, 41, 3);
  for (int i = 0; i < 100; ++i) (void)other.next_u64();
  CounterStream b(7, 42, 3);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(b.next_u64(), first[static_cast<std::size_t>(i)]);
}

TEST(CounterStream, SeedDrawAndStreamEachChangeTheNumbers) {
  const std::uint64_t base = CounterStream(7, 42, 3).next_u64();
  EXPECT_NE(CounterStream(8, 42, 3).next_u64(), base);
  EXPECT_NE(CounterStream(7, 43, 3).next_u64(), base);
  EXPECT_NE(CounterStream(7, 42, 4).next_u64(), base);
}

TEST(CounterStream, UniformsLieInTheUnitIntervalAndNormalsHaveUnitVariance) {
  CounterStream s(1, 0, 0);
  double sum = 0, sum_sq = 0, umin = 1, umax = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double u = s.uniform();
    umin = std::min(umin, u);
    umax = std::max(umax, u);
    const double z = s.normal();
    sum += z;
    sum_sq += z * z;
  }
  EXPECT_GT(umin, 0.0);
  EXPECT_LE(umax, 1.0);
  EXPECT_LT(umin, 1e-3);
  EXPECT_GT(umax, 1 - 1e-3);
  EXPECT_NEAR(sum / n, 0.0, 0.03);          // 4 standard errors
  EXPECT_NEAR(sum_sq / n, 1.0, 0.04);
}

}  // namespace
}  // namespace rotorforge::sim
