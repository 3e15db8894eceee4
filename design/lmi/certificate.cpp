#include "design/lmi/certificate.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "design/lmi/discrete_certificate.hpp"
#include "design/lmi/structural_checks.hpp"

namespace rotorforge::observer {

namespace {

double max_eig(const Eigen::MatrixXd& m) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (m + m.transpose()))
      .eigenvalues()
      .maxCoeff();
}

double min_eig(const Eigen::MatrixXd& m) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (m + m.transpose()))
      .eigenvalues()
      .minCoeff();
}

double spectral_norm(const Eigen::MatrixXd& m) {
  return m.size() == 0 ? 0.0 : Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues()(0);
}

// ||P||, the scale every definite condition is measured against (the LMIs are homogeneous).
double scale_of(const Eigen::MatrixXd& p) {
  return std::max(spectral_norm(p), std::numeric_limits<double>::min());
}

Eigen::MatrixXd blocks(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c,
                       const Eigen::MatrixXd& d) {
  Eigen::MatrixXd m(a.rows() + c.rows(), a.cols() + b.cols());
  m << a, b, c, d;
  return m;
}

std::string dims_of(const char* name, const Eigen::MatrixXd& m) {
  return std::string(name) + " is " + std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}

// The gains' sizes against the problem's; empty when consistent.
std::string gain_mismatch(const ObserverProblem& p, const ObserverGains& g) {
  const auto n = p.A.rows(), q = p.C.rows(), r = p.E.cols();
  std::string s;
  auto need = [&](const char* name, const Eigen::MatrixXd& m, Eigen::Index rows,
                  Eigen::Index cols) {
    if (m.rows() != rows || m.cols() != cols)
      s += (s.empty() ? "" : "; ") + dims_of(name, m) + ", expected " + std::to_string(rows) + "x" +
           std::to_string(cols);
  };
  need("P", g.P, n, n);
  need("Y", g.Y, n, q);
  need("F", g.F, r, q);
  if (g.L) need("L", *g.L, n, q);
  return s;
}

// Matrix conditions of Theorem 4.1 and of the fast law.
void theorem_conditions(const ObserverProblem& p, const ObserverGains& g, const Eigen::MatrixXd& L,
                        const CertificateTolerances& tol, Certificate& cert) {
  const double pn = scale_of(g.P);
  const Eigen::MatrixXd q = g.P * p.A - g.Y * p.C;  // P (A - L C) when Y = P L
  auto& cs = cert.conditions;

  cs.push_back(make_condition("P_symmetric", "P is symmetric", (g.P - g.P.transpose()).norm() / pn,
                              Relation::less, tol.equality, "P is not symmetric"));
  cert.min_eig_P = min_eig(g.P);
  cs.push_back(
      make_condition("P_positive_definite", "min eig(P) / ||P|| > 0 (Theorem 4.1: P > 0)",
                     cert.min_eig_P / pn, Relation::greater, tol.strict,
                     [&] { return std::string("P is not positive definite: min eig(P) = ") + format_number(cert.min_eig_P); }));
  cert.lyapunov_max_eig = max_eig(q + q.transpose());
  cs.push_back(make_condition(
      "lyapunov_51", "max eig(P A + A^T P - Y C - C^T Y^T) / ||P|| < 0 (51)",
      cert.lyapunov_max_eig / pn, Relation::less, -tol.strict,
      [&] { return std::string("P A + A^T P - Y C - C^T Y^T is not negative definite: its largest eigenvalue is ") +
          format_number(cert.lyapunov_max_eig); }));
  cert.equality_residual = (p.E.transpose() * g.P - g.F * p.C).norm() / pn;
  cs.push_back(make_condition(
      "equality_51", "||E^T P - F C|| / ||P|| is zero to rounding (51)", cert.equality_residual,
      Relation::less, tol.equality,
      [&] { return std::string("E^T P = F C does not hold: relative residual ") + format_number(cert.equality_residual); }));
  if (g.L) {
    const double scale = pn * L.norm() + g.Y.norm() + std::numeric_limits<double>::min();
    const double res = (g.P * L - g.Y).norm() / scale;
    cs.push_back(make_condition("gain_consistent", "L = P^-1 Y (52)", res, Relation::less,
                                tol.equality,
                                [&] { return std::string("the given L and Y disagree: ||P L - Y|| relative ") + format_number(res); }));
  }
  if (p.law == Law::fast) {
    // The fast law's condition, derived in design_lmis.hpp.
    const Eigen::MatrixXd ete = p.E.transpose() * g.P * p.E;
    const Eigen::MatrixXd xi =
        blocks(q + q.transpose(), -q.transpose() * p.E, -p.E.transpose() * q, -2.0 * p.sigma * ete);
    const double v = max_eig(xi);
    cs.push_back(make_condition(
        "fast_law_lmi",
        "max eig([[He(Q), -Q^T E], [-E^T Q, -2 sigma E^T P E]]) / ||P|| < 0, Q = P A - Y C", v / pn,
        Relation::less, -tol.strict,
        [&] { return std::string("the fast law's stability condition fails (largest eigenvalue ") + format_number(v) +
            "): raise sigma or lower the observer gain"; }));
  }
  const Eigen::VectorXcd poles = (p.A - L * p.C).eigenvalues();
  cert.poles.assign(poles.data(), poles.data() + poles.size());
  cert.spectral_abscissa = poles.real().maxCoeff();
  cs.push_back(make_condition(
      "observer_stable", "max Re eig(A - L C) < 0", cert.spectral_abscissa, Relation::less, 0.0,
      [&] { return std::string("A - L C is not stable: spectral abscissa ") + format_number(cert.spectral_abscissa); }));
}

void objective_conditions(const ObserverProblem& p, const ObserverGains& g, double value,
                          const CertificateTolerances& tol, Certificate& cert) {
  const double pn = scale_of(g.P);
  const Eigen::MatrixXd q = g.P * p.A - g.Y * p.C;
  const Objective& obj = p.objective;
  auto& cs = cert.conditions;
  // The decay_rate objective certifies the alpha it reached; the others the one requested.
  const bool maximised = obj.kind == ObjectiveKind::decay_rate;
  const double alpha = maximised ? value : obj.decay_rate;
  if (maximised || alpha > 0.0) {
    const double v = max_eig(q + q.transpose() + 2.0 * alpha * g.P);
    cs.push_back(make_condition("decay_rate_lmi", "max eig(He(P A - Y C) + 2 alpha P) / ||P|| < 0",
                                v / pn, Relation::less, -tol.strict,
                                [&] { return std::string("the decay-rate condition fails at alpha = ") + format_number(alpha); }));
    if (maximised)
      cs.push_back(make_condition(
          "decay_rate_requested", "the certified alpha reaches the requested decay_rate", alpha,
          Relation::greater, obj.decay_rate - 1e-12 * (1.0 + obj.decay_rate),
          [&] { return std::string("alpha = ") + format_number(alpha) + " is below the requested " + format_number(obj.decay_rate); }));
    cs.push_back(make_condition(
        "decay_rate_achieved", "-max Re eig(A - L C) >= alpha", -cert.spectral_abscissa,
        Relation::greater, alpha * (1.0 - 1e-9),
        [&] { return std::string("the poles decay at ") + format_number(-cert.spectral_abscissa) + " < alpha = " + format_number(alpha); }));
  }
  if (obj.kind == ObjectiveKind::min_gain) {
    const double ny = spectral_norm(g.Y);
    cs.push_back(make_condition("gain_bound", "||Y|| <= t, the reported gain bound", ny,
                                Relation::less, value + tol.equality * std::max(value, pn),
                                [&] { return std::string("||Y|| = ") + format_number(ny) + " exceeds the bound " + format_number(value); }));
  }
  if (obj.kind == ObjectiveKind::hinf) {
    // The bounded real lemma at the reported gamma (design_lmis.hpp), in Eigen alone.
    const auto n = g.P.rows(), q_out = g.Y.cols();
    const Eigen::MatrixXd he_i = q + q.transpose() + Eigen::MatrixXd::Identity(n, n);
    const Eigen::MatrixXd brl = blocks(he_i, g.Y, g.Y.transpose(), -value * value * Eigen::MatrixXd::Identity(q_out, q_out));
    const double v = max_eig(brl);
    const double scale = std::max(1.0, pn);
    cs.push_back(make_condition("hinf_brl", "max eig([[He(P A - Y C) + I, Y], [Y^T, -gamma^2 I]]) / max(1, ||P||) < 0",
                                v / scale, Relation::less, -tol.strict,
                                [&] { return std::string("the bounded real lemma fails at gamma = ") + format_number(value); }));
    // The least gamma with these P, Y: Schur complement of the (1,1) block.
    cert.hinf_gain = std::numeric_limits<double>::infinity();
    if (max_eig(he_i) < 0.0) {
      const Eigen::MatrixXd s = g.Y.transpose() * (-he_i).ldlt().solve(g.Y);
      cert.hinf_gain = std::sqrt(std::max(0.0, max_eig(s)));
    }
    cs.push_back(make_condition("hinf_gain", "the least gamma of the lemma with these P, Y is at most the reported one",
                                cert.hinf_gain, Relation::less, value * (1.0 + 1e-9) + 1e-12,
                                [&] { return std::string("the certified gain ") + format_number(cert.hinf_gain) + " exceeds the reported " +
                                    format_number(value); }));
  }
  if (obj.region.has_disk()) {
    const double c = *obj.region.disk_center, r = *obj.region.disk_radius;
    const double v = max_eig(blocks(-r * g.P, q - c * g.P, q.transpose() - c * g.P, -r * g.P));
    cs.push_back(make_condition("disk_lmi", "max eig([[-r P, Q - c P], [*, -r P]]) / ||P|| < 0",
                                v / pn, Relation::less, -tol.strict, "the disk condition fails"));
    double worst = 0.0;
    for (const auto& z : cert.poles) worst = std::max(worst, std::abs(z - c));
    cs.push_back(make_condition(
        "poles_in_disk", "max |eig(A - L C) - center| < radius", worst, Relation::less, r,
        [&] { return std::string("a pole lies ") + format_number(worst) + " from the disk center, radius " + format_number(r); }));
  }
  if (obj.region.has_sector()) {
    const double th = *obj.region.sector_half_angle_deg * M_PI / 180.0;
    const Eigen::MatrixXd he = q + q.transpose(), sk = q - q.transpose();
    const double v = max_eig(
        blocks(std::sin(th) * he, std::cos(th) * sk, -std::cos(th) * sk, std::sin(th) * he));
    cs.push_back(make_condition("sector_lmi", "max eig(sector LMI) / ||P|| < 0", v / pn,
                                Relation::less, -tol.strict, "the damping-sector condition fails"));
    double worst = 0.0;  // angle of -z from the positive real axis, degrees
    for (const auto& z : cert.poles) worst = std::max(worst, std::abs(std::arg(-z)) * 180.0 / M_PI);
    cs.push_back(make_condition("poles_in_sector",
                                "max angle of a pole from the negative real axis < theta [deg]",
                                worst, Relation::less, *obj.region.sector_half_angle_deg,
                                [&] { return std::string("a pole is ") + format_number(worst) + " deg from the negative real axis"; }));
  }
}

}  // namespace

const Condition* Certificate::find(const std::string& name) const {
  for (const auto& c : conditions)
    if (c.name == name) return &c;
  return nullptr;
}

Certificate certify(const ObserverProblem& problem, const ObserverGains& gains,
                    double objective_value, const CertificateTolerances& tol) {
  return certify(problem, structural_conditions(problem), gains, objective_value, tol);
}

Certificate certify(const ObserverProblem& problem, const std::vector<Condition>& structural,
                    const ObserverGains& gains, double objective_value, const CertificateTolerances& tol) {
  Certificate cert;
  cert.conditions = structural;
  if (cert.conditions.front().passed) {
    const std::string mismatch = gain_mismatch(problem, gains);
    cert.conditions.push_back(
        make_condition("gain_dimensions", "P, Y, F (and L) match the model's sizes",
                       mismatch.empty() ? 0.0 : 1.0, Relation::equal, 0.0, mismatch));
    if (mismatch.empty()) {
      const bool finite = gains.P.allFinite() && gains.Y.allFinite() && gains.F.allFinite() &&
                          (!gains.L || gains.L->allFinite());
      cert.conditions.push_back(make_condition("finite", "every entry of P, Y, F, L is finite",
                                               finite ? 0.0 : 1.0, Relation::equal, 0.0,
                                               "a matrix holds NaN or Inf"));
      if (finite) {
        const Eigen::MatrixXd L =
            gains.L ? *gains.L : Eigen::MatrixXd(gains.P.ldlt().solve(gains.Y));
        theorem_conditions(problem, gains, L, tol, cert);
        objective_conditions(problem, gains, objective_value, tol, cert);
        if (problem.sample_period > 0.0) {
          const DiscreteMargins dm =
              discrete_conditions(problem, gains.F, L, problem.sample_period, tol.strict, cert.conditions);
          cert.discrete_spectral_radius = dm.spectral_radius;
        }
      }
    }
  }
  cert.passed = true;
  for (const auto& c : cert.conditions) {
    if (c.passed) continue;
    cert.passed = false;
    cert.first_failure = c.name;
    cert.reason = c.explanation;
    break;
  }
  return cert;
}

}  // namespace rotorforge::observer
