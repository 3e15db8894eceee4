// The certificate of the sampled observer (design/lmi/discrete_certificate.hpp) and the
// take-off model built from the spec's vehicle (never the paper's drag in silence).
#include "design/lmi/discrete_certificate.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "design/lmi/builtin_models.hpp"
#include "design/lmi/design_observer.hpp"
#include "design/lmi/observer_yaml.hpp"

namespace rotorforge::observer {
namespace {

TEST(DiscreteCertificate, CoversTheObserverThatRunsAtTheSamplePeriod) {
  for (Law law : {Law::adaptive, Law::fast}) {
    // GIVEN the default take-off design at the controller's 1 ms
    ObserverProblem p = takeoff_problem();
    p.law = law;
    p.sample_period = 1e-3;
    const ObserverDesign d = design_observer(p);
    // THEN its certificate holds the two discrete conditions, and they pass
    ASSERT_TRUE(d.certificate.passed) << d.certificate.first_failure;
    ASSERT_NE(d.certificate.find("discrete_error_stable"), nullptr);
    ASSERT_NE(d.certificate.find("discrete_lyapunov"), nullptr);
    // AND the spectral radius is that of exp(h Ac), from the continuous error poles
    const Eigen::VectorXcd poles = error_dynamics(d.problem, d.F, d.L).eigenvalues();
    double expected = 0.0;
    for (Eigen::Index i = 0; i < poles.size(); ++i) expected = std::max(expected, std::exp(1e-3 * poles(i).real()));
    EXPECT_NEAR(d.certificate.discrete_spectral_radius, expected, 1e-12);
    EXPECT_LT(d.certificate.discrete_spectral_radius, 1.0);
  }
}

TEST(DiscreteCertificate, WithoutASamplePeriodOnlyTheContinuousConditionsAreChecked) {
  const ObserverDesign d = design_observer(takeoff_problem());
  EXPECT_EQ(d.certificate.find("discrete_error_stable"), nullptr);
  EXPECT_TRUE(std::isnan(d.certificate.discrete_spectral_radius));
}

TEST(DiscreteCertificate, AnUnstableSampledErrorMapFailsByName) {
  // A fault law of the wrong sign (Gamma < 0) makes the fault mode grow: the continuous
  // conditions on (P, Y, F) cannot see it, the sampled map's spectral radius does.
  ObserverProblem p = takeoff_problem();
  const ObserverDesign d = design_observer(p);
  p.Gamma = -p.Gamma;
  std::vector<Condition> out;
  const DiscreteMargins m = discrete_conditions(p, d.F, d.L, 1e-3, 1e-9, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].name, "discrete_error_stable");
  EXPECT_FALSE(out[0].passed);
  EXPECT_GT(m.spectral_radius, 1.0);
}

TEST(TakeoffModel, TakesItsDragOverMassFromTheVehicle) {
  // GIVEN a vehicle with d_z = 0.3 N s/m and m = 1.5 kg (not the paper's 0.005 1/s)
  VehicleParams<double> v{};
  v.mass = 1.5;
  v.translational_drag[2] = 0.3;
  const double k = takeoff_drag_over_mass(v);
  EXPECT_DOUBLE_EQ(k, 0.2);
  // THEN the built-in take-off models carry it, from the spec's block or without one
  const YAML::Node block = YAML::Load("observer: {law: fast}")["observer"];
  EXPECT_DOUBLE_EQ(observer_problem_from_yaml(block, "spec.yaml", k).A(1, 1), -0.2);
  EXPECT_DOUBLE_EQ(observer_problem_from_yaml(YAML::Node(), "spec.yaml", k).A(1, 1), -0.2);
  const YAML::Node printed = YAML::Load("observer: {model: takeoff-printed}")["observer"];
  EXPECT_DOUBLE_EQ(observer_problem_from_yaml(printed, "spec.yaml", k).A(1, 0), -0.2);
  // AND the design for it certifies
  EXPECT_TRUE(design_observer(observer_problem_from_yaml(block, "spec.yaml", k)).certificate.passed);
}

}  // namespace
}  // namespace rotorforge::observer
