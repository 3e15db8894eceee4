// The certificate of an observer design, computed with Eigen alone from the matrices, never
// from what a solver reports: an answer that fails it is not a design.
//
// In order (the first failing condition is named):
//   structural_checks.hpp: dimensions, Gamma > 0, sigma > 0 (fast law), rank(E) = r,
//                          rank(CE) = rank(E), detectability
//   P_symmetric, P_positive_definite           min eig(P) / ||P|| > tol
//   lyapunov_51      max eig(P A + A^T P - Y C - C^T Y^T) / ||P|| < -tol      (51)
//   equality_51      ||E^T P - F C|| / ||P|| < tol_eq                         (51)
//   gain_consistent  ||P L - Y|| small, when L is given as well as Y          (52)
//   fast_law_lmi     the fast law's condition (design_lmis.hpp), law = fast
//   observer_stable  spectral abscissa of A - L C < 0
//   objective        decay_rate_lmi, decay_rate_achieved | gain_bound | hinf_brl, hinf_gain
//                    (the bounded real lemma of design_lmis.hpp), and for a pole region
//                    disk_lmi, poles_in_disk, sector_lmi, poles_in_sector
//   discrete         discrete_error_stable, discrete_lyapunov: the exactly sampled observer at
//                    problem.sample_period (when > 0), discrete_certificate.hpp
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "design/lmi/condition.hpp"
#include "design/lmi/observer_problem.hpp"

namespace rotorforge::observer {

struct CertificateTolerances {
  double strict = 1e-9;    // a definite condition must hold by this much, relative to ||P||
  double equality = 1e-6;  // equalities, relative
};

struct ObserverGains {
  Eigen::MatrixXd P, Y, F;
  std::optional<Eigen::MatrixXd> L;  // certified as given when present; else P^-1 Y
};

struct Certificate {
  bool passed = false;
  std::string first_failure;  // name of the first failing condition; empty when passed
  std::string reason;         // its explanation
  std::vector<Condition> conditions;
  std::vector<std::complex<double>> poles;  // eig(A - L C)

  // Headline margins (NaN when not evaluated).
  double min_eig_P = std::numeric_limits<double>::quiet_NaN();
  double lyapunov_max_eig = std::numeric_limits<double>::quiet_NaN();   // of (51), absolute
  double equality_residual = std::numeric_limits<double>::quiet_NaN();  // relative to ||P||
  double spectral_abscissa = std::numeric_limits<double>::quiet_NaN();  // of A - L C
  // of exp(h Ac), the sampled error map (problem.sample_period > 0; discrete_certificate.hpp)
  double discrete_spectral_radius = std::numeric_limits<double>::quiet_NaN();
  // hinf: the least gamma for which the bounded real lemma holds with the given P and Y,
  // sqrt(max eig(Y^T (-(He(Q) + I))^-1 Y)), computed here; an upper bound on the L2 gain from
  // measurement noise to e_x, infinity when He(Q) + I is not negative definite.
  double hinf_gain = std::numeric_limits<double>::quiet_NaN();

  const Condition* find(const std::string& name) const;
};

// objective_value: the decay rate alpha for decay_rate, the bound t for min_gain, the gain
// gamma for hinf.
Certificate certify(const ObserverProblem& problem, const ObserverGains& gains,
                    double objective_value, const CertificateTolerances& tol = {});
// The same with the problem's structural_conditions(problem) already computed (they depend on
// the problem alone; design_observer computes them once for all its solves).
Certificate certify(const ObserverProblem& problem, const std::vector<Condition>& structural,
                    const ObserverGains& gains, double objective_value, const CertificateTolerances& tol = {});

}  // namespace rotorforge::observer
