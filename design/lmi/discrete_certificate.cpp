#include "design/lmi/discrete_certificate.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <string>
#include <unsupported/Eigen/KroneckerProduct>
#include <unsupported/Eigen/MatrixFunctions>

namespace rotorforge::observer {

namespace {

double symmetric_extreme_eig(const Eigen::MatrixXd& m, bool largest) {
  const Eigen::VectorXd e =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (m + m.transpose())).eigenvalues();
  return largest ? e.maxCoeff() : e.minCoeff();
}

}  // namespace

Eigen::MatrixXd error_dynamics(const ObserverProblem& p, const Eigen::MatrixXd& F, const Eigen::MatrixXd& L) {
  const Eigen::Index n = p.A.rows(), r = p.E.cols();
  const Eigen::MatrixXd gamma_f = p.Gamma * F;
  const bool fast = p.law == Law::fast;
  const Eigen::MatrixXd kp = fast ? gamma_f : Eigen::MatrixXd::Zero(r, p.C.rows());
  const Eigen::MatrixXd ki = fast ? Eigen::MatrixXd(p.sigma * gamma_f) : gamma_f;
  Eigen::MatrixXd ac = Eigen::MatrixXd::Zero(n + r, n + r);
  ac.topLeftCorner(n, n) = p.A - (L + p.E * kp) * p.C;
  ac.topRightCorner(n, r) = p.E;
  ac.bottomLeftCorner(r, n) = -ki * p.C;
  return ac;
}

Eigen::MatrixXd discrete_error_map(const ObserverProblem& p, const Eigen::MatrixXd& F, const Eigen::MatrixXd& L,
                                   double h) {
  return Eigen::MatrixXd((h * error_dynamics(p, F, L)).exp());
}

DiscreteMargins discrete_conditions(const ObserverProblem& p, const Eigen::MatrixXd& F, const Eigen::MatrixXd& L,
                                    double h, double strict, std::vector<Condition>& out) {
  DiscreteMargins m;
  const Eigen::MatrixXd phi = discrete_error_map(p, F, L, h);
  m.spectral_radius = phi.allFinite() ? phi.eigenvalues().cwiseAbs().maxCoeff()
                                      : std::numeric_limits<double>::infinity();
  out.push_back(make_condition(
      "discrete_error_stable", "spectral radius of exp(h Ac), the error map of the observer that runs, < 1",
      m.spectral_radius, Relation::less, 1.0 - strict,
      [&] { return std::string("the sampled observer's errors do not decay: spectral radius ") + format_number(m.spectral_radius) +
          " at h = " + format_number(h) + " s"; }));
  if (!(m.spectral_radius < 1.0)) return m;
  // Stein equation Phi^T X Phi - X = -I as (Phi^T (x) Phi^T - I) vec(X) = -vec(I).
  const Eigen::Index k = phi.rows();
  const Eigen::MatrixXd kron = Eigen::kroneckerProduct(phi.transpose(), phi.transpose()).eval() -
                               Eigen::MatrixXd::Identity(k * k, k * k);
  const Eigen::VectorXd rhs = -Eigen::Map<const Eigen::VectorXd>(Eigen::MatrixXd::Identity(k, k).eval().data(), k * k);
  const Eigen::VectorXd vx = kron.partialPivLu().solve(rhs);
  Eigen::MatrixXd x = Eigen::Map<const Eigen::MatrixXd>(vx.data(), k, k);
  x = 0.5 * (x + x.transpose());
  const double xn = std::max(x.norm(), std::numeric_limits<double>::min());
  m.min_eig_X = symmetric_extreme_eig(x, false) / xn;
  m.lyapunov_max_eig = symmetric_extreme_eig(phi.transpose() * x * phi - x, true) / xn;
  const bool ok = x.allFinite() && m.min_eig_X > strict && m.lyapunov_max_eig < -strict;
  out.push_back(make_condition(
      "discrete_lyapunov", "X > 0 and Phi^T X Phi - X < 0 for the Stein solution X (relative to ||X||)",
      ok ? m.lyapunov_max_eig : std::max(m.lyapunov_max_eig, -m.min_eig_X), Relation::less, -strict,
      [&] { return std::string("no discrete Lyapunov matrix: min eig(X)/||X|| = ") + format_number(m.min_eig_X) +
          ", max eig(Phi^T X Phi - X)/||X|| = " + format_number(m.lyapunov_max_eig); }));
  return m;
}

}  // namespace rotorforge::observer
