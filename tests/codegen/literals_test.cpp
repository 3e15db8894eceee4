// Numbers in generated code parse back to exactly the design's value.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "codegen/literals.hpp"

namespace rotorforge::codegen {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(Literals, DoublesParseBackToTheSameBits) {
  // GIVEN values of every magnitude, including subnormals and the awkward decimal ones
  std::mt19937_64 rng(7);
  std::vector<double> values = {0.001, 0.1, 1.0 / 3.0, 2.98e-6, 1.14e-7, 9.81, -0.0, 1e-310,
                                std::numeric_limits<double>::max(), std::numeric_limits<double>::min()};
  for (int i = 0; i < 2000; ++i) {
    std::uint64_t bits = rng();
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (std::isfinite(x)) values.push_back(x);
  }
  for (double x : values) {
    // WHEN written as a double literal and read back by strtod
    const std::string lit = double_literal(x);
    const double back = std::strtod(lit.c_str(), nullptr);
    // THEN the bits are identical
    EXPECT_TRUE(same_bits(back, x)) << lit;
  }
}

TEST(Literals, FloatsParseBackToTheNearestFloat) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  // Normal floats only: a non-zero value below FLT_MIN is refused (next test).
  std::uniform_int_distribution<int> exponent(-37, 38);
  for (int i = 0; i < 2000; ++i) {
    const double x = mantissa(rng) * std::pow(10.0, exponent(rng));
    if (std::fabs(x) < 1.2e-38) continue;
    const std::string lit = float_literal(x);
    ASSERT_EQ(lit.back(), 'f') << lit;
    const float back = std::strtof(lit.c_str(), nullptr);
    const float nearest = static_cast<float>(x);
    EXPECT_EQ(std::memcmp(&back, &nearest, sizeof back), 0) << x << " -> " << lit;
  }
}

// GIVEN non-zero values that float rounds to 0 or to a subnormal WHEN written as float THEN
// refused (a zero thrust coefficient or sample period would change the law silently); zero
// itself and the smallest normal float are fine.
TEST(Literals, FloatUnderflowIsRefused) {
  for (double x : {1e-50, -1e-50, 1e-39, -3e-39, 1e-45, 1e-300, 5e-324})
    EXPECT_THROW((void)float_literal(x), std::invalid_argument) << x;
  EXPECT_EQ(float_literal(0.0), "0.0f");
  EXPECT_NO_THROW((void)float_literal(1.17549435e-38));
  EXPECT_NO_THROW((void)double_literal(1e-300));
}

TEST(Literals, IntegralValuesStillPrintAsFloatingLiterals) {
  EXPECT_EQ(double_literal(2.0), "2.0");
  EXPECT_EQ(float_literal(2.0), "2.0f");
  EXPECT_EQ(double_literal(-0.0), "-0.0");
  EXPECT_EQ(double_literal(0.001), "0.001");
  EXPECT_EQ(float_literal(0.001), "0.00100000005f");
  EXPECT_EQ(double_literal(1e-5), "1.0000000000000001e-05");
  EXPECT_EQ(double_literal(1e20), "1e+20");  // an exponent makes it a floating literal already
}

TEST(Literals, NonFiniteAndFloatOverflowAreRefused) {
  EXPECT_THROW(double_literal(std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(double_literal(std::nan("")), std::invalid_argument);
  EXPECT_THROW(float_literal(1e300), std::invalid_argument);
}

}  // namespace
}  // namespace rotorforge::codegen
