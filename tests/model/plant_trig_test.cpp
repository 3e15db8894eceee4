// The plant's sin_cos (design/model/plant_trig.hpp): a sine and cosine to within an ulp or
// two of the C library's, and one value per angle whether a double or a simd lane (with any
// neighbours) computes it: the batched engine's lanes fly the scalar engine's vehicle.
#include <gtest/gtest.h>

#include <cmath>
#include <experimental/simd>

#include "design/model/plant_trig.hpp"

namespace rotorforge::model {
namespace {

namespace stdx = std::experimental;

double ulp_of(double v) { return std::nextafter(std::fabs(v), INFINITY) - std::fabs(v); }

TEST(PlantTrig, IsTheSineAndCosineToAboutAnUlp) {
  double worst = 0;
  for (int i = -200000; i <= 200000; ++i) {
    const double x = i * 7.3e-5;  // [-14.6, 14.6] rad, every quadrant many times
    double s, c;
    sin_cos(x, s, c);
    worst = std::fmax(worst, std::fabs(s - std::sin(x)) / ulp_of(std::sin(x)));
    worst = std::fmax(worst, std::fabs(c - std::cos(x)) / ulp_of(std::cos(x)));
  }
  EXPECT_LE(worst, 2.0);
  // Beyond the reduction's range (and for what is not a number) the library's own values.
  for (double x : {2e5, -3e7, 1e300}) {
    double s, c;
    sin_cos(x, s, c);
    EXPECT_EQ(s, std::sin(x));
    EXPECT_EQ(c, std::cos(x));
  }
  double s, c;
  sin_cos(std::nan(""), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

TEST(PlantTrig, ASimdLaneGivesTheScalarValueWhateverItsNeighbours) {
  using V = stdx::native_simd<double>;
  const double angles[] = {0.3, -2.5, 7.0, 1e4, -0.01, 3e6, 0.7853981633974483, 42.0, -1.5707963267948966, NAN};
  for (double a : angles)
    for (double neighbour : angles)
      for (std::size_t lane = 0; lane < V::size(); ++lane) {
        V x(neighbour);
        x[lane] = a;
        V s, c;
        sin_cos(x, s, c);
        double s1, c1;
        sin_cos(a, s1, c1);
        if (std::isnan(a)) {
          EXPECT_TRUE(std::isnan(s[lane]) && std::isnan(c[lane]));
          continue;
        }
        EXPECT_EQ(s[lane], s1) << a << " next to " << neighbour;
        EXPECT_EQ(c[lane], c1) << a << " next to " << neighbour;
      }
}

}  // namespace
}  // namespace rotorforge::model
