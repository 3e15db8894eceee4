#include <gtest/gtest.h>

#include <cmath>

#include "design/sim/fault.hpp"

namespace rotorforge::sim {
namespace {

TEST(FaultSpec, PaperStepScheduleIsDisjoint) {
  const FaultSpec f = FaultSpec::paper_steps();
  EXPECT_EQ(f.value(0.0), 1.0);
  EXPECT_EQ(f.value(6.999), 1.0);
  EXPECT_EQ(f.value(7.0), 1.5);
  EXPECT_EQ(f.value(20.0), 1.5);  // 1.5 holds on [7, 20]
  EXPECT_EQ(f.value(20.001), 0.5);
}

TEST(FaultSpec, PaperSine) {
  const FaultSpec f = FaultSpec::paper_sine();
  EXPECT_DOUBLE_EQ(f.value(1.0), 1.5 * std::sin(1.0));
  EXPECT_EQ(FaultSpec{}.value(3.0), 0.0);
}

}  // namespace
}  // namespace rotorforge::sim
