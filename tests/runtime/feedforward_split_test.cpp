// The feedforward split of the desired angle (runtime/controller.hpp, step 3;
// gains.feedforward_frequency > 0): the angle the reference alone asks for gets its own fast
// filter, the rest keeps the slow one.
//
// The bound. The lag estimate of closed_loop.hpp, (2 zeta / wn) sqrt(9/8) |G(i)|, comes from the filter lagging the reference's own tilt (the circle's centripetal
// acceleration seen from the yawing frame). With the split that part goes through the fast
// filter, so wn is the feedforward frequency; the slow filter sees only the feedback
// correction, which is small once the vehicle tracks. The test allows 1.5 times the estimate,
// as the tracking tests do.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "tests/runtime/closed_loop.hpp"

namespace rotorforge {
namespace {

using testing::Actuation;
using testing::TrackingResult;
using testing::fly_paper_reference;
using testing::lag_error_estimate;

// The setting the split is made for (the built-in spec's start gains, docs/tuning.md): the
// attitude error on the raw desired angle, the tilt from the measured yaw, the pole-placement
// gains for Table 1's vehicle. The slow filter is then in the derivatives only; on the
// filtered angle (the paper's default here) a 3 rad/s lag inside the 2.3 rad/s position loop
// would be unstable.
ControllerConfig<double> split_setting() { return testing::builtin_kind_config(); }

TEST(FeedforwardSplit, TracksWithinTheFastFiltersLagWhereOneSlowFilterCannot) {
  // GIVEN a slow command filter (3 rad/s, the kind that keeps disturbances out of the torque)
  ControllerConfig<double> config = split_setting();
  config.gains.filter_frequency = 3.0;
  const TrackingResult slow = fly_paper_reference(config, Actuation::kInputs);
  config.gains.filter_frequency = 10.0;
  const TrackingResult ten = fly_paper_reference(config, Actuation::kInputs);
  // WHEN the reference's own angle gets a 50 rad/s filter of its own
  config.gains.filter_frequency = 3.0;
  config.gains.feedforward_frequency = 50.0;
  const TrackingResult split = fly_paper_reference(config, Actuation::kInputs);
  const double bound = 1.5 * lag_error_estimate(config.gains, 50.0);
  std::cout << "[ measured ] rms position error: one 3 rad/s filter " << slow.rms_position_error
            << " m, one 10 rad/s filter " << ten.rms_position_error << " m, split 3 + 50 rad/s "
            << split.rms_position_error << " m (bound " << bound << " m)\n";
  // THEN the helix is tracked within the fast filter's lag bound, several times better than
  // with either single filter
  ASSERT_TRUE(split.finite);
  EXPECT_LT(split.rms_position_error, bound);
  EXPECT_GT(slow.rms_position_error, 5.0 * split.rms_position_error);
  EXPECT_GT(ten.rms_position_error, 2.0 * split.rms_position_error);
}

TEST(FeedforwardSplit, AReferenceThatAsksForNoTiltGivesTheUnsplitCommandsBitForBit) {
  // GIVEN a hover reference (no acceleration, no velocity: the reference's own angle is 0)
  // and a start 0.5 m off with some tilt and rates
  ControllerConfig<double> config = split_setting();
  ControllerConfig<double> split_config = config;
  split_config.gains.feedforward_frequency = 80.0;
  Controller<double> plain(config), split(split_config);
  Reference<double> r{};
  r.position[2] = 1.0;
  double x[12] = {0.05, 0.1, -0.04, 0.0, 0.2, 0.01, 0.5, 0.0, -0.3, 0.1, 0.4, 0.0};
  // WHEN both fly the same states for 2000 samples
  for (int k = 0; k < 2000; ++k) {
    const Command<double> a = plain.update(x, r), b = split.update(x, r);
    // THEN every command is the same to the last bit (the fast filter adds exact zeros)
    for (int i = 0; i < 4; ++i) ASSERT_EQ(a.u[i], b.u[i]) << "sample " << k << ", U" << i + 1;
    ASSERT_EQ(a.status, b.status) << "sample " << k;
    for (int i = 0; i < 12; ++i) x[i] *= 0.999;  // a state that moves, deterministically
  }
}

TEST(FeedforwardSplit, TheSplitIsOffAtZeroAndWithANonFiniteFrequency) {
  // GIVEN the helix with the split off (0) and with a frequency that is not a frequency
  ControllerConfig<double> config = split_setting();
  const TrackingResult off = fly_paper_reference(config, Actuation::kInputs);
  config.gains.feedforward_frequency = std::nan("");
  const TrackingResult nan = fly_paper_reference(config, Actuation::kInputs);
  // THEN both fly the paper's single filter: the same error to the last bit
  EXPECT_EQ(off.rms_position_error, nan.rms_position_error);
}

}  // namespace
}  // namespace rotorforge
