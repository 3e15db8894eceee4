// Physics invariants of the plant and the integrator.
#include <gtest/gtest.h>

#include <cmath>

#include "design/model/plant.hpp"
#include "design/model/vehicle_cases.hpp"
#include "design/sim/simulator.hpp"

namespace rotorforge {
namespace {

using model::Plant;
using model::PlantInput;
using model::PlantModel;
using model::State;

PlantInput hover_input(const VehicleParams<double>& p) {
  PlantInput in;
  Mixer<double> mixer(p, INFINITY);
  const double u[4] = {0, 0, 0, p.gravity};
  double req[4];
  mixer.to_rotor_speeds_squared(u, req, in.rotor_speed_squared);
  return in;
}

State integrate(const Plant& plant, const PlantInput& in, State x, double h, double duration) {
  const long n = std::lround(duration / h);
  for (long k = 0; k < n; ++k) sim::rk4_step(plant, in, h, x);
  return x;
}

class BothPlants : public ::testing::TestWithParam<PlantModel> {};

TEST_P(BothPlants, HoverIsAnEquilibrium) {
  // GIVEN the nominal vehicle at rest with U4 = g and zero torques
  const VehicleParams<double> p = model::table1_case(1);
  const Plant plant(p, GetParam());
  State x{};
  x[kX] = 1.0; x[kY] = -2.0; x[kZ] = 3.0; x[kPsi] = 0.4;
  // WHEN it flies 10 s
  const State end = integrate(plant, hover_input(p), x, 1e-3, 10.0);
  // THEN it stays put
  for (int i = 0; i < kStateSize; ++i) EXPECT_NEAR(end[i], x[i], 1e-12) << "state " << i;
}

TEST_P(BothPlants, FreeFallMatchesParabolaWithDragOff) {
  VehicleParams<double> p = model::table1_case(1);
  for (double& d : p.translational_drag) d = 0.0;
  const Plant plant(p, GetParam());
  const double t = 3.0;
  const State end = integrate(plant, PlantInput{}, State{}, 1e-3, t);
  EXPECT_NEAR(end[kZ], -0.5 * p.gravity * t * t, 1e-9);
  EXPECT_NEAR(end[kDZ], -p.gravity * t, 1e-9);
  EXPECT_NEAR(end[kX], 0.0, 1e-15);
}

TEST_P(BothPlants, DragSlowsAFallingVehicle) {
  const VehicleParams<double> p = model::table1_case(1);
  const Plant plant(p, GetParam());
  const State end = integrate(plant, PlantInput{}, State{}, 1e-3, 3.0);
  EXPECT_GT(end[kDZ], -p.gravity * 3.0);
}

INSTANTIATE_TEST_SUITE_P(Plants, BothPlants, ::testing::Values(PlantModel::kDesign, PlantModel::kRigidBody),
                         [](const auto& info) { return std::string(model::to_string(info.param)); });

TEST(Rk4, ErrorFallsSixteenfoldWhenTheStepHalves) {
  // GIVEN a tumbling, translating vehicle with unequal rotor speeds (nonlinear coupling)
  const VehicleParams<double> p = model::table1_case(1);
  const Plant plant(p, PlantModel::kRigidBody);
  PlantInput in = hover_input(p);
  in.rotor_speed_squared[1] *= 1.3;
  in.rotor_speed_squared[2] *= 0.8;
  State x0{};
  x0[kDPhi] = 0.8; x0[kDTheta] = -0.6; x0[kDPsi] = 0.5; x0[kDX] = 1.0;
  const double T = 2.0;
  const State ref = integrate(plant, in, x0, 1e-4, T);
  auto err = [&](double h) {
    const State e = integrate(plant, in, x0, h, T);
    double m = 0;
    for (int i = 0; i < kStateSize; ++i) m = std::max(m, std::fabs(e[i] - ref[i]));
    return m;
  };
  const double e1 = err(0.02), e2 = err(0.01);
  // THEN fourth order: the ratio is close to 2^4.
  EXPECT_GT(e1 / e2, 12.0);
  EXPECT_LT(e1 / e2, 20.0);
}

TEST(Plants, AgreeNearHoverAndDifferAtLargeRates) {
  const VehicleParams<double> p = model::table1_case(1);
  const Plant design(p, PlantModel::kDesign), rigid(p, PlantModel::kRigidBody);
  const PlantInput in = hover_input(p);
  State near{}, far{};
  near[kPhi] = 0.01; near[kTheta] = -0.01; near[kDPhi] = 0.01; near[kDTheta] = 0.02; near[kDPsi] = 0.01;
  far[kPhi] = 0.6; far[kTheta] = -0.5; far[kDPhi] = 2.0; far[kDTheta] = -1.5; far[kDPsi] = 2.5;
  State dn, rn, df, rf;
  design.derivative(near, in, dn);
  rigid.derivative(near, in, rn);
  design.derivative(far, in, df);
  rigid.derivative(far, in, rf);
  double near_gap = 0, far_gap = 0;
  for (int i : {kDPhi, kDTheta, kDPsi}) {
    near_gap = std::max(near_gap, std::fabs(dn[i] - rn[i]));
    far_gap = std::max(far_gap, std::fabs(df[i] - rf[i]));
  }
  EXPECT_LT(near_gap, 1e-3);
  EXPECT_GT(far_gap, 0.5);
  // Translation is the same law in both models.
  for (int i : {kDX, kDY, kDZ}) EXPECT_DOUBLE_EQ(df[i], rf[i]);
}

TEST(Plants, PerturbedInertiaSeesScaledInputs) {
  // A plant with inertia 25 % low sees (J_nom / J_plant) U of the nominal controller.
  const VehicleParams<double> nominal = model::table1_case(1);
  const VehicleParams<double> light = model::table1_case(2);
  Mixer<double> mixer(nominal, INFINITY);
  const double u[4] = {0.2, -0.1, 0.05, 9.81};
  double req[4], w[4];
  mixer.to_rotor_speeds_squared(u, req, w);
  double got[4];
  Plant(light, PlantModel::kDesign).inputs_from_rotors(w, got);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], u[i] / 0.75, 1e-12);
  EXPECT_NEAR(got[3], u[3], 1e-12);
}

TEST(VehicleCases, Table1CasesFollowTheErrata) {
  EXPECT_DOUBLE_EQ(model::table1_case(2).inertia[0], 0.9375);
  EXPECT_DOUBLE_EQ(model::table1_case(2).inertia[2], 1.875);
  EXPECT_DOUBLE_EQ(model::table1_case(3).inertia[2], 3.625);
  EXPECT_DOUBLE_EQ(model::table1_case(3).inertia[0], 1.25);
}

}  // namespace
}  // namespace rotorforge
