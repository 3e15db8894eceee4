// Every reference kind gives velocity and acceleration (and yaw rate and acceleration) that
// are the derivatives of what it gives as position and yaw.
#include <gtest/gtest.h>

#include <cmath>

#include "design/sim/reference.hpp"
#include "design/sim/scenario.hpp"

namespace rotorforge::sim {
namespace {

void expect_consistent_derivatives(const ReferenceSpec& s, double t0, double t1) {
  const double h = 1e-5;
  for (double t = t0; t < t1; t += 0.173) {
    const Reference<double> r = evaluate(s, t), a = evaluate(s, t - h), b = evaluate(s, t + h);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(r.velocity[i], (b.position[i] - a.position[i]) / (2 * h), 1e-5) << to_string(s.kind) << " t " << t;
      EXPECT_NEAR(r.acceleration[i], (b.velocity[i] - a.velocity[i]) / (2 * h), 1e-5) << to_string(s.kind) << " t " << t;
    }
    EXPECT_NEAR(r.yaw_rate, (b.yaw - a.yaw) / (2 * h), 1e-5);
    EXPECT_NEAR(r.yaw_acceleration, (b.yaw_rate - a.yaw_rate) / (2 * h), 1e-5);
  }
}

TEST(Reference, CircleHasItsRadiusPeriodAndHeight) {
  ReferenceSpec s;
  s.kind = ReferenceSpec::Kind::kCircle;
  s.radius = 2.0;
  s.period = 8.0;
  s.height = 1.5;
  s.point[0] = 1.0;
  s.point[1] = -1.0;
  for (double t = 0; t < 16; t += 0.5) {
    const Reference<double> r = evaluate(s, t);
    EXPECT_NEAR(std::hypot(r.position[0] - 1.0, r.position[1] + 1.0), 2.0, 1e-12);
    EXPECT_DOUBLE_EQ(r.position[2], 1.5);
    EXPECT_NEAR(std::hypot(r.velocity[0], r.velocity[1]), 2.0 * 2 * M_PI / 8.0, 1e-12);
  }
  const Reference<double> a = evaluate(s, 1.0), b = evaluate(s, 9.0);
  EXPECT_NEAR(a.position[0], b.position[0], 1e-12);
  expect_consistent_derivatives(s, 0.1, 16);
}

TEST(Reference, FigureEightCrossesItsCentreTwicePerPeriod) {
  ReferenceSpec s;
  s.kind = ReferenceSpec::Kind::kFigure8;
  s.radius = 1.5;
  s.period = 12.0;
  s.height = 1.0;
  for (double t : {0.0, 6.0, 12.0}) {
    const Reference<double> r = evaluate(s, t);
    EXPECT_NEAR(r.position[0], 0.0, 1e-12);
    EXPECT_NEAR(r.position[1], 0.0, 1e-12);
  }
  EXPECT_NEAR(evaluate(s, 3.0).position[0], 1.5, 1e-12);   // the far ends of the eight
  EXPECT_NEAR(evaluate(s, 9.0).position[0], -1.5, 1e-12);
  expect_consistent_derivatives(s, 0.1, 24);
}

TEST(Reference, BuiltInMissionsExistAndAreSmooth) {
  for (const char* name : {"takeoff-hover-land", "waypoint-square", "figure8"}) {
    const Scenario* sc = find_scenario(builtin_scenarios(), name);
    ASSERT_NE(sc, nullptr) << name;
    expect_consistent_derivatives(sc->reference, 0.05, sc->duration);
  }
  const Scenario* thl = find_scenario(builtin_scenarios(), "takeoff-hover-land");
  EXPECT_NEAR(evaluate(thl->reference, 8.0).position[2], 2.0, 1e-12);
  EXPECT_NEAR(evaluate(thl->reference, 19.0).position[2], 0.0, 1e-12);
  const Scenario* sq = find_scenario(builtin_scenarios(), "waypoint-square");
  const Reference<double> corner = evaluate(sq->reference, 12.75);
  EXPECT_NEAR(corner.position[0], 2.0, 1e-12);
  EXPECT_NEAR(corner.position[1], 2.0, 1e-12);
  EXPECT_NEAR(corner.velocity[0], 0.0, 1e-12);
  // Each side is straight: along the side from (2, 0) to (2, 2), x stays 2 and z 2.
  for (double t = 8.5; t <= 12.5; t += 0.1) {
    EXPECT_NEAR(evaluate(sq->reference, t).position[0], 2.0, 1e-9) << t;
    EXPECT_NEAR(evaluate(sq->reference, t).position[2], 2.0, 1e-9) << t;
  }
}

}  // namespace
}  // namespace rotorforge::sim
