// Fault-tolerant inputs (Controller::set_input_fault_estimates, runtime/controller.hpp step
// 6): each estimated additive fault on U1..U4 is subtracted from its input before mixing.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/runtime/closed_loop.hpp"

namespace rotorforge {
namespace {

TEST(InputFaultCompensation, EachEstimateIsSubtractedFromItsOwnInput) {
  // GIVEN two controllers in the same state, one told of faults on all four inputs
  const ControllerConfig<double> config = testing::paper_config<double>();
  Controller<double> plain(config), told(config);
  const double f[4] = {0.03, -0.02, 0.01, 0.7};
  told.set_input_fault_estimates(f);
  const double x[12] = {0.02, 0.1, -0.01, 0.0, 0.3, 0.05, 0.9, 0.1, 0.1, 0.4, 0.2, 0.3};
  const Reference<double> r = testing::paper_reference(1.0);
  // WHEN both compute a command
  const Command<double> a = plain.update(x, r), b = told.update(x, r);
  // THEN each input the law asks for is the plain one minus its estimate
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(b.u[i], a.u[i] - f[i], 1e-12) << "U" << i + 1;
}

TEST(InputFaultCompensation, ANonFiniteEstimateIsNonFiniteInput) {
  // GIVEN a non-finite estimate on the yaw channel
  Controller<double> c(testing::paper_config<double>());
  const double f[4] = {0.0, 0.0, std::numeric_limits<double>::quiet_NaN(), 0.0};
  c.set_input_fault_estimates(f);
  const double x[12] = {};
  // WHEN a command is computed THEN it is the safe command with kStatusNonFiniteInput
  const Command<double> cmd = c.update(x, testing::paper_reference(0.0));
  EXPECT_NE(cmd.status & kStatusNonFiniteInput, 0u);
  for (double u : cmd.u) EXPECT_TRUE(std::isfinite(u));
}

}  // namespace
}  // namespace rotorforge
