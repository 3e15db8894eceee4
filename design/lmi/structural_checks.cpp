#include "design/lmi/structural_checks.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <complex>
#include <sstream>

namespace rotorforge::observer {

namespace {

std::string shape(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}

std::vector<std::string> dimension_mismatches(const ObserverProblem& p) {
  std::vector<std::string> out;
  const auto n = p.A.rows();
  if (n == 0 || p.A.cols() != n)
    out.push_back("A must be square and non-empty, it is " + shape(p.A));
  if (p.B.rows() != n)
    out.push_back("B must have " + std::to_string(n) + " rows (A is " + shape(p.A) + "), it is " +
                  shape(p.B));
  if (p.C.rows() == 0 || p.C.cols() != n)
    out.push_back("C must have " + std::to_string(n) + " columns and at least one row, it is " +
                  shape(p.C));
  if (p.E.rows() != n || p.E.cols() == 0)
    out.push_back("E must have " + std::to_string(n) + " rows and at least one column, it is " +
                  shape(p.E));
  const auto r = p.E.cols();
  if (p.Gamma.rows() != r || p.Gamma.cols() != r)
    out.push_back("Gamma must be " + std::to_string(r) + "x" + std::to_string(r) + " (E has " +
                  std::to_string(r) + " columns), it is " + shape(p.Gamma));
  return out;
}

// Modes of A with Re(lambda) >= 0 that C does not see: rank [lambda I - A; C] < n.
std::vector<std::complex<double>> undetectable_modes(const Eigen::MatrixXd& a,
                                                     const Eigen::MatrixXd& c) {
  const auto n = a.rows();
  const double scale = 1.0 + a.norm() + c.norm();
  std::vector<std::complex<double>> out;
  const Eigen::VectorXcd eig = Eigen::EigenSolver<Eigen::MatrixXd>(a, false).eigenvalues();
  for (Eigen::Index i = 0; i < eig.size(); ++i) {
    const std::complex<double> lambda = eig(i);
    if (lambda.real() < -1e-9 * scale) continue;  // stable modes need not be observable
    Eigen::MatrixXcd pbh(n + c.rows(), n);
    pbh.topRows(n) = lambda * Eigen::MatrixXcd::Identity(n, n) - a.cast<std::complex<double>>();
    pbh.bottomRows(c.rows()) = c.cast<std::complex<double>>();
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXcd>(pbh).singularValues();
    if (sv(sv.size() - 1) < 1e-9 * scale) out.push_back(lambda);
  }
  return out;
}

std::string format_modes(const std::vector<std::complex<double>>& modes) {
  std::ostringstream s;
  for (std::size_t i = 0; i < modes.size(); ++i) {
    if (i) s << ", ";
    s << modes[i].real();
    if (modes[i].imag() != 0.0)
      s << (modes[i].imag() > 0 ? "+" : "-") << std::abs(modes[i].imag()) << "i";
  }
  return s.str();
}

}  // namespace

int numerical_rank(const Eigen::MatrixXd& m, double relative_tolerance) {
  if (m.size() == 0) return 0;
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues();
  if (sv.size() == 0 || sv(0) == 0.0) return 0;
  int rank = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i) rank += sv(i) > relative_tolerance * sv(0) ? 1 : 0;
  return rank;
}

std::vector<Condition> structural_conditions(const ObserverProblem& p) {
  std::vector<Condition> out;
  const auto mismatches = dimension_mismatches(p);
  std::string joined;
  for (const auto& m : mismatches) joined += (joined.empty() ? "" : "; ") + m;
  out.push_back(make_condition("dimensions", "A, B, C, E and Gamma have consistent sizes",
                               double(mismatches.size()), Relation::equal, 0.0, joined));
  if (!mismatches.empty()) return out;

  const Eigen::MatrixXd gs = 0.5 * (p.Gamma + p.Gamma.transpose());
  const bool gamma_symmetric = (p.Gamma - gs).norm() <= 1e-12 * (1.0 + gs.norm());
  const double gamma_min =
      gamma_symmetric ? Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(gs).eigenvalues().minCoeff()
                      : -1.0;
  out.push_back(make_condition(
      "gamma_positive_definite",
      "the learning rate Gamma is symmetric positive definite (Theorem 4.1)", gamma_min,
      Relation::greater, 0.0,
      gamma_symmetric ? "Gamma has a non-positive eigenvalue; the fault law (49) needs Gamma > 0"
                      : "Gamma is not symmetric; the fault law (49) needs a symmetric Gamma > 0"));
  if (p.law == Law::fast)
    out.push_back(make_condition(
        "sigma_positive", "the fast law's integral weight sigma is positive", p.sigma,
        Relation::greater, 0.0, "sigma must be positive: the fast law integrates sigma e_y"));

  const int r = static_cast<int>(p.E.cols());
  const int rank_e = numerical_rank(p.E);
  out.push_back(
      make_condition("fault_directions_independent", "rank(E) equals the number of faults r",
                     rank_e, Relation::equal, r,
                     [&] { return std::string("rank(E) = ") + std::to_string(rank_e) + " < r = " + std::to_string(r) +
                         ": some combination of faults moves no state, so it cannot be estimated"; }));
  const int rank_ce = numerical_rank(p.C * p.E);
  out.push_back(make_condition(
      "rank_CE", "rank(CE) = rank(E), needed for E^T P = F C with P > 0", rank_ce, Relation::equal,
      rank_e,
      [&] { return std::string("rank(CE) = ") + std::to_string(rank_ce) + " < rank(E) = " + std::to_string(rank_e) +
          ": a fault direction does not show in the measured output directly, and E^T P = F C "
          "would need E^T P E = F C E to be positive definite, impossible when C E loses rank"; }));
  const auto modes = undetectable_modes(p.A, p.C);
  out.push_back(make_condition(
      "detectable", "(A, C) is detectable: every mode with Re >= 0 is observable (PBH test)",
      double(modes.size()), Relation::equal, 0.0,
      [&] { return std::string("the mode(s) ") + format_modes(modes) +
          " of A are not asymptotically stable and cannot be seen in y = C x, so no gain L makes "
          "A - L C stable"; }));
  return out;
}

}  // namespace rotorforge::observer
