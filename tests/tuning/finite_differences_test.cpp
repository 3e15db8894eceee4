// Finite-difference probes: central inside the box, one-sided at a bound, never outside.
#include <gtest/gtest.h>

#include "design/tuning/finite_differences.hpp"

namespace rotorforge::tuning {
namespace {

TEST(FiniteDifferences, CentralInsideOneSidedAtABoundExactForLinearFunctions) {
  const std::vector<double> lb = {0, 0, 0}, ub = {1, 1, 1};
  const std::vector<double> x = {0.5, 1.0, 0.0};  // inside, at the upper bound, at the lower one
  const Probes p = make_probes(x, lb, ub, 0.01);
  ASSERT_EQ(p.points.size(), 4u);  // two for the inside entry, one for each bound entry
  EXPECT_GE(p.plus[0], 0);
  EXPECT_GE(p.minus[0], 0);
  EXPECT_EQ(p.plus[1], -1);
  EXPECT_EQ(p.minus[2], -1);
  for (const auto& q : p.points)
    for (std::size_t i = 0; i < q.size(); ++i) {
      EXPECT_GE(q[i], lb[i]);
      EXPECT_LE(q[i], ub[i]);
    }
  auto f = [](const std::vector<double>& v) { return 3 * v[0] - 2 * v[1] + 0.5 * v[2] + 1; };
  std::vector<double> values;
  for (const auto& q : p.points) values.push_back(f(q));
  const std::vector<double> d = difference_quotients(p, values, f(x));
  EXPECT_NEAR(d[0], 3.0, 1e-12);
  EXPECT_NEAR(d[1], -2.0, 1e-12);
  EXPECT_NEAR(d[2], 0.5, 1e-12);
}

TEST(FiniteDifferences, CentralDifferencesCancelTheSecondOrderTerm) {
  const std::vector<double> x = {0.3};
  const Probes p = make_probes(x, {-1}, {1}, 0.01);
  std::vector<double> values;
  for (const auto& q : p.points) values.push_back(q[0] * q[0]);
  EXPECT_NEAR(difference_quotients(p, values, 0.09)[0], 0.6, 1e-12);
}

}  // namespace
}  // namespace rotorforge::tuning
