// sw(s) of the sliding-mode laws: sign as printed, and the two boundary-layer forms.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/switching.hpp"

namespace rotorforge {
namespace {

TEST(Switching, SignIsThePrintedDiscontinuousSwitch) {
  // GIVEN the printed sign switch WHEN evaluated on both sides of and at s = 0
  // THEN it is -1, 0, +1 regardless of the boundary layer
  EXPECT_EQ(switching_function(Switching::kSign, -1e-9, 0.1), -1.0);
  EXPECT_EQ(switching_function(Switching::kSign, 0.0, 0.1), 0.0);
  EXPECT_EQ(switching_function(Switching::kSign, 3.0, 0.1), 1.0);
}

TEST(Switching, SignAtZeroAndNaNIsPositiveZeroInBothScalars) {
  // GIVEN the branch-free sign WHEN s is +0, -0 or NaN THEN sw is +0 exactly (the bits of
  // the printed sign(0) = 0), in double and in float
  for (double s : {0.0, -0.0, std::nan("")}) {
    const double d = switching_function(Switching::kSign, s, 0.0);
    EXPECT_EQ(d, 0.0);
    EXPECT_FALSE(std::signbit(d));
    const float f = switching_function(Switching::kSign, static_cast<float>(s), 0.0f);
    EXPECT_EQ(f, 0.0f);
    EXPECT_FALSE(std::signbit(f));
  }
  EXPECT_EQ(switching_function(Switching::kSign, -1e-30f, 0.0f), -1.0f);
  EXPECT_EQ(switching_function(Switching::kSign, 1e-30f, 0.0f), 1.0f);
}

TEST(Switching, SaturationIsLinearInsideTheLayerAndSignOutside) {
  // GIVEN a boundary layer Phi = 0.2
  const double phi = 0.2;
  // WHEN s lies inside THEN sw = s / Phi; WHEN outside THEN +-1
  EXPECT_DOUBLE_EQ(switching_function(Switching::kSaturation, 0.05, phi), 0.25);
  EXPECT_DOUBLE_EQ(switching_function(Switching::kSaturation, -0.1, phi), -0.5);
  EXPECT_EQ(switching_function(Switching::kSaturation, 0.5, phi), 1.0);
  EXPECT_EQ(switching_function(Switching::kSaturation, -7.0, phi), -1.0);
}

TEST(Switching, TanhIsSmoothAndBounded) {
  const double phi = 0.2;
  EXPECT_DOUBLE_EQ(switching_function(Switching::kTanh, 0.1, phi), std::tanh(0.5));
  EXPECT_LT(std::fabs(switching_function(Switching::kTanh, 1e3, phi)), 1.0 + 1e-15);
  // odd function
  EXPECT_DOUBLE_EQ(switching_function(Switching::kTanh, -0.1, phi),
                   -switching_function(Switching::kTanh, 0.1, phi));
}

TEST(Switching, NonPositiveLayerIsTheSignLimit) {
  // GIVEN Phi <= 0 (or NaN) WHEN a boundary-layer form is asked THEN it is sign(s), the
  // Phi -> 0 limit, and never a division by zero
  for (Switching form : {Switching::kSaturation, Switching::kTanh}) {
    EXPECT_EQ(switching_function(form, 0.3, 0.0), 1.0);
    EXPECT_EQ(switching_function(form, -0.3, -1.0), -1.0);
    EXPECT_EQ(switching_function(form, 0.3, std::nan("")), 1.0);
  }
}

TEST(Switching, FloatMatchesDouble) {
  EXPECT_FLOAT_EQ(switching_function(Switching::kTanh, 0.03f, 0.05f),
                  static_cast<float>(std::tanh(0.6)));
}

}  // namespace
}  // namespace rotorforge
