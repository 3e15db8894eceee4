// Controller::update with a HeadingMemo (runtime/desired_attitude.hpp): controllers that fly
// one reference side by side share the cosine and sine of the yaw they invert (41) with. The
// commands must be update()'s to the last bit, whether the memo answers or not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "tests/runtime/closed_loop.hpp"

namespace rotorforge {
namespace {

bool same_bits(const Command<double>& a, const Command<double>& b) {
  return std::memcmp(a.u, b.u, sizeof a.u) == 0 &&
         std::memcmp(a.rotor_speed_squared, b.rotor_speed_squared, sizeof a.rotor_speed_squared) == 0 &&
         a.status == b.status;
}

// Four lanes of one configuration, each with its own state, on one reference; the plain
// controllers call update(x, r), the shared ones update(x, r, memo) with one memo for all.
void expect_shared_commands_equal_plain_ones(const ControllerConfig<double>& config) {
  constexpr int kLanes = 4;
  std::vector<Controller<double>> plain(kLanes, Controller<double>(config));
  std::vector<Controller<double>> shared(kLanes, Controller<double>(config));
  HeadingMemo<double> memo{};
  std::mt19937 rng(5);
  std::normal_distribution<double> off(0.0, 0.05);
  int compared = 0;
  for (int k = 0; k < 400; ++k) {
    const double t = 0.001 * k;
    Reference<double> r{{std::cos(t), std::sin(t), 1.0 + 0.1 * t}, {-std::sin(t), std::cos(t), 0.1},
                        {-std::cos(t), -std::sin(t), 0.0}, std::sin(0.5 * t), 0.5 * std::cos(0.5 * t),
                        -0.25 * std::sin(0.5 * t)};
    // Yaws of both signs of zero, and one beyond pi (bounded before the trigonometry).
    if (k == 100) r.yaw = 0.0;
    if (k == 101) r.yaw = -0.0;
    if (k == 102) r.yaw = 7.0;
    for (int l = 0; l < kLanes; ++l) {
      double x[12] = {off(rng), off(rng), off(rng), off(rng), r.yaw + off(rng), off(rng),
                      r.position[0] + off(rng), off(rng), r.position[1] + off(rng), off(rng),
                      r.position[2] + off(rng), off(rng)};
      // Two lanes measure exactly the reference's yaw, the measured-yaw laws' case of a hit.
      if (l >= 2) x[kPsi] = r.yaw;
      const Command<double> a = plain[l].update(x, r);
      const Command<double> b = shared[l].update(x, r, memo);
      EXPECT_TRUE(same_bits(a, b)) << "step " << k << ", lane " << l;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 1600);
}

TEST(SharedHeading, TheReferenceYawsLawGivesUpdatesCommandsBitForBit) {
  // GIVEN the paper's setting (the tilt from the reference yaw, Remark 3.1) WHEN four lanes
  // share one heading memo THEN every command is the one update(x, r) gives
  expect_shared_commands_equal_plain_ones(testing::paper_config<double>());
}

TEST(SharedHeading, TheMeasuredYawsLawWithTheSplitGivesUpdatesCommandsBitForBit) {
  // GIVEN the built-in kind of setting (the measured yaw, the feedforward split) WHEN the
  // lanes' yaws differ and sometimes agree THEN every command is still update()'s
  ControllerConfig<double> config = testing::builtin_kind_config();
  config.gains.feedforward_frequency = 50.0;
  expect_shared_commands_equal_plain_ones(config);
}

}  // namespace
}  // namespace rotorforge
