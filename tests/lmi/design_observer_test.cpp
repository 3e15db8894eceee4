// Observer design: Theorem 4.1 solved with each objective, certified, on the take-off model.
#include "design/lmi/design_observer.hpp"

#include <gtest/gtest.h>

#include "design/common/errors.hpp"
#include "design/lmi/builtin_models.hpp"

namespace rotorforge::observer {
namespace {

double spectral_norm(const Eigen::MatrixXd& m) { return m.jacobiSvd().singularValues()(0); }
double min_eig(const Eigen::MatrixXd& m) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues()(0);
}

void expect_certified(const ObserverDesign& d) {
  EXPECT_TRUE(d.certificate.passed) << d.certificate.first_failure << ": " << d.certificate.reason;
  // The certificate is recomputed here from the returned matrices, not trusted.
  const Certificate again = certify(d.problem, {d.P, d.Y, d.F, d.L}, d.objective_value);
  EXPECT_TRUE(again.passed) << again.first_failure << ": " << again.reason;
  EXPECT_LT((d.P * d.L - d.Y).norm(), 1e-9 * d.Y.norm());  // L = P^-1 Y (52)
  // The scaling: the largest eigenvalue of E^T P E is 1.
  EXPECT_NEAR(spectral_norm(d.problem.E.transpose() * d.P * d.problem.E), 1.0, 1e-12);
}

TEST(DesignObserver, DefaultDesignCertifiesOnTheCorrectedAndThePrintedModel) {
  for (const auto& p : {takeoff_problem(), takeoff_printed_problem()}) {
    for (Law law : {Law::adaptive, Law::fast}) {
      ObserverProblem q = p;
      q.law = law;
      const ObserverDesign d = design_observer(q);
      SCOPED_TRACE(p.model + " " + law_name(law));
      expect_certified(d);
      if (law == Law::fast) {
        EXPECT_NE(d.certificate.find("fast_law_lmi"), nullptr);
      }
      // Default objective: well damped (45 degree sector) and faster than 1/s.
      EXPECT_LT(d.certificate.spectral_abscissa, -kDefaultDecayRate);
      EXPECT_LT(d.solve_seconds, 1.0);
    }
  }
}

TEST(DesignObserver, DecayRateIsAtLeastTheRequestedOne) {
  ObserverProblem p = takeoff_problem();
  p.objective.region = PoleRegion{};  // no disk: the requested rate is imposed as is
  p.objective.decay_rate = 2.5;
  const ObserverDesign d = design_observer(p);
  expect_certified(d);
  EXPECT_DOUBLE_EQ(d.objective_value, 2.5);
  EXPECT_GE(-d.certificate.spectral_abscissa, 2.5);
  EXPECT_EQ(d.solver_calls, 1);
}

TEST(DesignObserver, DecayRateIsMaximisedInsideTheDisk) {
  ObserverProblem p = takeoff_problem();
  p.objective.region = PoleRegion{};
  p.objective.region.disk_center = -3.0;
  p.objective.region.disk_radius = 2.0;  // poles within [-5, -1] on the real axis
  p.objective.decay_rate = 1.5;
  const ObserverDesign d = design_observer(p);
  expect_certified(d);
  EXPECT_GE(d.objective_value, 1.5);
  EXPECT_GT(d.objective_value, 5.0 * (1.0 - 2e-3));  // the disk's left edge, within bisection
  EXPECT_GE(-d.certificate.spectral_abscissa, d.objective_value);
  for (const auto& z : d.certificate.poles) EXPECT_LT(std::abs(z + 3.0), 2.0);
  EXPECT_GT(d.solver_calls, 1);
}

TEST(DesignObserver, PolesLieInsideTheDiskAndTheSector) {
  ObserverProblem p = takeoff_printed_problem();
  p.objective.kind = ObjectiveKind::feasibility;
  p.objective.decay_rate = 0.0;
  p.objective.region.disk_center = -4.0;
  p.objective.region.disk_radius = 1.5;
  p.objective.region.sector_half_angle_deg = 20.0;
  const ObserverDesign d = design_observer(p);
  expect_certified(d);
  for (const auto& z : d.certificate.poles) {
    EXPECT_LT(std::abs(z + 4.0), 1.5);
    EXPECT_LT(std::abs(std::arg(-z)), 20.0 * 3.14159265358979 / 180.0);
  }
}

TEST(DesignObserver, MinGainReportsTheBoundItAchievesAndBeatsFeasibility) {
  ObserverProblem p = takeoff_problem();
  p.objective.kind = ObjectiveKind::min_gain;
  p.objective.region = PoleRegion{};
  p.objective.decay_rate = 1.0;
  const ObserverDesign g = design_observer(p);
  expect_certified(g);
  EXPECT_NEAR(g.objective_value, spectral_norm(g.Y), 1e-6 * g.objective_value);
  // ||Y|| / min eig(P) bounds ||L|| and is scale-free: the minimum is below any other design's.
  p.objective.kind = ObjectiveKind::feasibility;
  const ObserverDesign f = design_observer(p);
  EXPECT_LE(spectral_norm(g.Y) / min_eig(g.P), spectral_norm(f.Y) / min_eig(f.P) * (1.0 + 1e-6));
  // ||L|| <= ||Y|| / min eig(P) exactly; ||Y|| <= t holds to the solver's accuracy (its
  // relative tolerances are 1e-8), which the certificate's gain_bound condition allows.
  EXPECT_LE(spectral_norm(g.L), g.objective_value / min_eig(g.P) * (1.0 + 1e-6));
  EXPECT_LE(spectral_norm(g.L), spectral_norm(g.Y) / min_eig(g.P) * (1.0 + 1e-12));
}

TEST(DesignObserver, UnobservableAltitudeIsRejectedWithItsReason) {
  ObserverProblem p = takeoff_problem();
  p.C = Eigen::MatrixXd(1, 2);
  p.C << 0.0, 1.0;
  try {
    design_observer(p);
    FAIL() << "an undetectable pair (A, C) was accepted";
  } catch (const NoSolution& e) {
    EXPECT_EQ(e.stage(), "lmi");
    EXPECT_NE(std::string(e.what()).find("detectable"), std::string::npos) << e.what();
  }
}

TEST(DesignObserver, RankDeficientCEIsRejectedWithItsReason) {
  ObserverProblem p = takeoff_problem();
  p.C = Eigen::MatrixXd(1, 2);
  p.C << 1.0, 0.0;
  try {
    design_observer(p);
    FAIL() << "rank(CE) < rank(E) was accepted";
  } catch (const NoSolution& e) {
    EXPECT_NE(std::string(e.what()).find("rank_CE"), std::string::npos) << e.what();
  }
}

TEST(DesignObserver, UnreachableRegionHasNoSolution) {
  ObserverProblem p = takeoff_problem();
  p.objective.region = PoleRegion{};
  p.objective.region.disk_center = 5.0;  // entirely in the right half-plane
  p.objective.region.disk_radius = 1.0;
  try {
    design_observer(p);
    FAIL() << "an unstable pole region was accepted";
  } catch (const NoSolution& e) {
    EXPECT_EQ(e.stage(), "lmi");
    EXPECT_NE(std::string(e.what()).find("dual infeasible"), std::string::npos) << e.what();
  }
}

TEST(DesignObserver, FastLawNeedsSigmaLargeEnoughForTheGain) {
  // Xi < 0 bounds the observer's speed by sigma (about 4 sigma for A - L C = -k I): a decay
  // rate of 10/s is out of reach with sigma = 0.1/s, and within reach with sigma = 5/s.
  ObserverProblem p = takeoff_problem();
  p.law = Law::fast;
  p.objective.region = PoleRegion{};
  p.objective.decay_rate = 10.0;
  p.sigma = 0.1;
  EXPECT_THROW(design_observer(p), NoSolution);
  p.sigma = 5.0;
  expect_certified(design_observer(p));
}

TEST(DesignObserver, BadParametersAreInputErrors) {
  ObserverProblem p = takeoff_problem();
  p.Gamma(0, 0) = -1.0;
  EXPECT_THROW(design_observer(p), InputError);
  p = takeoff_problem();
  p.B = Eigen::MatrixXd::Ones(3, 1);
  EXPECT_THROW(design_observer(p), InputError);
  p = takeoff_problem();
  p.objective.region.sector_half_angle_deg = 95.0;
  EXPECT_THROW(design_observer(p), InputError);
}

}  // namespace
}  // namespace rotorforge::observer
