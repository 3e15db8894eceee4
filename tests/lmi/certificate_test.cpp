// The certificate, on the paper's own gains (61) and on broken variants of them.
#include "design/lmi/certificate.hpp"

#include <gtest/gtest.h>

#include "design/lmi/builtin_models.hpp"

namespace rotorforge::observer {
namespace {

ObserverProblem feasibility(ObserverProblem p) {
  p.objective = Objective{};
  p.objective.kind = ObjectiveKind::feasibility;
  return p;
}

// (61) with P = I: Y = P L = L.
ObserverGains paper_gains() {
  ObserverGains g;
  g.P = Eigen::MatrixXd::Identity(2, 2);
  g.Y = paper_gain_L();
  g.F = paper_gain_F();
  return g;
}

TEST(Certificate, PaperGainsCertifyAgainstThePrintedModel) {
  const Certificate c = certify(feasibility(takeoff_printed_problem()), paper_gains(), 0.0);
  EXPECT_TRUE(c.passed) << c.first_failure << ": " << c.reason;
  EXPECT_TRUE(c.first_failure.empty());
  // P A + A^T P - L - L^T = -I exactly for the printed A (the -d_z/m entry cancels 0.995).
  EXPECT_NEAR(c.lyapunov_max_eig, -1.0, 1e-12);
  EXPECT_NEAR(c.min_eig_P, 1.0, 1e-15);
  EXPECT_EQ(c.equality_residual, 0.0);
  // A - L C = [[-0.5, 23.5519], [-23.5519, -0.5]]: lightly damped poles at -0.5 +- 23.55i.
  EXPECT_NEAR(c.spectral_abscissa, -0.5, 1e-9);
  ASSERT_EQ(c.poles.size(), 2u);
  EXPECT_NEAR(std::abs(c.poles[0].imag()), 23.5519, 1e-4);
}

TEST(Certificate, PaperGainsAlsoCertifyAgainstTheCorrectedModel) {
  const Certificate c = certify(feasibility(takeoff_problem()), paper_gains(), 0.0);
  EXPECT_TRUE(c.passed) << c.first_failure << ": " << c.reason;
  EXPECT_LT(c.lyapunov_max_eig, -0.99);
}

TEST(Certificate, CorruptedGainFailsNamingTheLyapunovCondition) {
  ObserverGains g = paper_gains();
  g.Y(0, 0) = -0.5;  // L11 = -0.5: the (1,1) entry of He(A - L) becomes +1
  g.L = g.Y;         // ship L too (P = I)
  const Certificate c = certify(feasibility(takeoff_printed_problem()), g, 0.0);
  EXPECT_FALSE(c.passed);
  EXPECT_EQ(c.first_failure, "lyapunov_51");
  EXPECT_NE(c.reason.find("not negative definite"), std::string::npos);
  ASSERT_NE(c.find("observer_stable"), nullptr);
  EXPECT_FALSE(c.find("observer_stable")->passed);  // trace(A - L C) = 0: not stable
}

TEST(Certificate, WrongFFailsTheEquality) {
  ObserverGains g = paper_gains();
  g.F << 1.0, 0.0;
  const Certificate c = certify(feasibility(takeoff_printed_problem()), g, 0.0);
  EXPECT_EQ(c.first_failure, "equality_51");
}

TEST(Certificate, InconsistentLAndYAreCaught) {
  ObserverGains g = paper_gains();
  g.L = paper_gain_L() * 1.01;
  const Certificate c = certify(feasibility(takeoff_printed_problem()), g, 0.0);
  EXPECT_EQ(c.first_failure, "gain_consistent");
}

TEST(Certificate, IndefinitePIsNotPositiveDefinite) {
  ObserverGains g = paper_gains();
  g.P(0, 0) = -1.0;
  const Certificate c = certify(feasibility(takeoff_printed_problem()), g, 0.0);
  EXPECT_EQ(c.first_failure, "P_positive_definite");
}

TEST(Certificate, NonFiniteEntriesFailFirst) {
  ObserverGains g = paper_gains();
  g.Y(1, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(certify(feasibility(takeoff_printed_problem()), g, 0.0).first_failure, "finite");
}

TEST(Certificate, VelocityOnlyMeasurementIsNotDetectable) {
  ObserverProblem p = feasibility(takeoff_problem());
  p.C = Eigen::MatrixXd(1, 2);
  p.C << 0.0, 1.0;  // altitude unmeasured: its mode at 0 is invisible
  ObserverGains g;
  g.P = Eigen::MatrixXd::Identity(2, 2);
  g.Y = Eigen::MatrixXd::Zero(2, 1);
  g.F = Eigen::MatrixXd::Ones(1, 1);
  const Certificate c = certify(p, g, 0.0);
  EXPECT_EQ(c.first_failure, "detectable");
  EXPECT_NE(c.reason.find("cannot be seen"), std::string::npos);
}

TEST(Certificate, AltitudeOnlyMeasurementLosesRankOfCE) {
  ObserverProblem p = feasibility(takeoff_problem());
  p.C = Eigen::MatrixXd(1, 2);
  p.C << 1.0, 0.0;  // C E = 0: the fault does not show in y directly
  ObserverGains g;
  g.P = Eigen::MatrixXd::Identity(2, 2);
  g.Y = Eigen::MatrixXd::Zero(2, 1);
  g.F = Eigen::MatrixXd::Ones(1, 1);
  const Certificate c = certify(p, g, 0.0);
  EXPECT_EQ(c.first_failure, "rank_CE");
  EXPECT_NE(c.reason.find("rank(CE) = 0 < rank(E) = 1"), std::string::npos);
}

TEST(Certificate, InconsistentSizesAreNamed) {
  ObserverProblem p = feasibility(takeoff_problem());
  p.E = Eigen::MatrixXd::Ones(3, 1);
  const Certificate c = certify(p, paper_gains(), 0.0);
  EXPECT_EQ(c.first_failure, "dimensions");
  EXPECT_NE(c.reason.find("E must have 2 rows"), std::string::npos);
  ObserverGains g = paper_gains();
  g.F = Eigen::MatrixXd::Ones(2, 2);
  EXPECT_EQ(certify(feasibility(takeoff_problem()), g, 0.0).first_failure, "gain_dimensions");
}

TEST(Certificate, ObjectiveConditionsAreCheckedAgainstTheClaimedValues) {
  // The paper's poles -0.5 +- 23.55i: decay rate 0.4 holds, 0.6 does not; far outside a
  // 45 degree sector.
  ObserverProblem p = takeoff_printed_problem();
  p.objective = Objective{};
  p.objective.kind = ObjectiveKind::decay_rate;
  EXPECT_TRUE(certify(p, paper_gains(), 0.4).passed);
  EXPECT_EQ(certify(p, paper_gains(), 0.6).first_failure, "decay_rate_lmi");
  p.objective.region.sector_half_angle_deg = 45.0;
  EXPECT_EQ(certify(p, paper_gains(), 0.4).first_failure, "sector_lmi");
  p.objective.kind = ObjectiveKind::min_gain;
  p.objective.region = PoleRegion{};
  const double norm_y = paper_gain_L().jacobiSvd().singularValues()(0);
  EXPECT_TRUE(certify(p, paper_gains(), norm_y * 1.0000001).passed);
  EXPECT_EQ(certify(p, paper_gains(), norm_y * 0.99).first_failure, "gain_bound");
}

}  // namespace
}  // namespace rotorforge::observer
