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
  std::uniform_int_distribution<int> exponent(-40, 38);
  for (int i = 0; i < 2000; ++i) {
    const double x = mantissa(rng) * std::pow(10.0, exponent(rng));
    const std::string lit = float_literal(x);
    ASSERT_EQ(lit.back(), 'f') << lit;
    const float back = std::strtof(lit.c_str(), nullptr);
    const float nearest = static_cast<float>(x);
    EXPECT_EQ(std::memcmp(&back, &nearest, sizeof back), 0) << x << " -> " << lit;
  }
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
