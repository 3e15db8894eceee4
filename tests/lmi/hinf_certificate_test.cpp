// The H-infinity objective (design_lmis.hpp, hinf_brl): the L2 gain from measurement noise to
// the state estimation error of (48), minimised by CSDP subject to (51) and certified by the
// bounded real lemma in Eigen. The certified gain must bound the true H-infinity norm of
// (s I - (A - L C))^-1 L, computed here by a frequency sweep.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <complex>

#include "design/lmi/builtin_models.hpp"
#include "design/lmi/certificate.hpp"
#include "design/lmi/design_observer.hpp"

namespace rotorforge::observer {
namespace {

ObserverProblem hinf_takeoff() {
  ObserverProblem p = takeoff_problem();
  p.objective.kind = ObjectiveKind::hinf;
  p.sample_period = 1e-3;
  return p;
}

// max over w of the largest singular value of (j w I - Acl)^-1 L, on a log grid fine enough
// for these well-damped poles.
double swept_hinf_norm(const Eigen::MatrixXd& acl, const Eigen::MatrixXd& l) {
  const auto n = acl.rows();
  double worst = 0.0;
  for (int k = 0; k <= 4000; ++k) {
    const double w = std::pow(10.0, -4.0 + 8.0 * k / 4000.0);
    const Eigen::MatrixXcd m = std::complex<double>(0.0, w) * Eigen::MatrixXcd::Identity(n, n) - acl.cast<std::complex<double>>();
    const Eigen::MatrixXcd h = m.partialPivLu().solve(l.cast<std::complex<double>>());
    worst = std::max(worst, Eigen::JacobiSVD<Eigen::MatrixXcd>(h).singularValues()(0));
  }
  return worst;
}

TEST(HinfCertificate, AcceptsTheSolversAnswerAndBoundsTheSweptNorm) {
  const ObserverProblem p = hinf_takeoff();
  const ObserverDesign d = design_observer(p);
  // THEN the answer is certified, (51) included, and the lemma's gamma is the reported one
  ASSERT_TRUE(d.certificate.passed) << d.certificate.first_failure << ": " << d.certificate.reason;
  EXPECT_NE(d.certificate.find("lyapunov_51"), nullptr);
  EXPECT_NE(d.certificate.find("hinf_brl"), nullptr);
  EXPECT_GT(d.objective_value, 0.0);
  EXPECT_LE(d.certificate.hinf_gain, d.objective_value * (1.0 + 1e-9));
  // AND the certified gain bounds the true norm of the noise-to-error transfer, and is close
  // to it (the lemma is exact for the best P; (51) and the pole region share this P)
  const double norm = swept_hinf_norm(p.A - d.L * p.C, d.L);
  EXPECT_GE(d.certificate.hinf_gain, norm * (1.0 - 1e-9)) << "swept " << norm;
  EXPECT_LT(d.certificate.hinf_gain, 2.0 * norm) << "swept " << norm;
}

TEST(HinfCertificate, RejectsAPerturbedAnswer) {
  const ObserverProblem p = hinf_takeoff();
  const ObserverDesign d = design_observer(p);
  const ObserverGains g{d.P, d.Y, d.F, std::nullopt};
  // A gain reported 10 % below what the lemma certifies is not certified.
  const Certificate low = certify(p, g, 0.9 * d.certificate.hinf_gain);
  EXPECT_FALSE(low.passed);
  EXPECT_EQ(low.first_failure, "hinf_brl");
  // Nor is a Y pushed off the solution: the lemma fails at the reported gamma.
  ObserverGains off = g;
  off.Y(1, 1) *= 3.0;
  off.Y(0, 1) += 2.0;
  EXPECT_FALSE(certify(p, off, d.objective_value).passed);
}

}  // namespace
}  // namespace rotorforge::observer
