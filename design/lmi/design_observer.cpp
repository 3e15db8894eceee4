#include "design/lmi/design_observer.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <optional>
#include <sstream>

#include "design/common/errors.hpp"
#include "design/lmi/design_lmis.hpp"
#include "design/lmi/solve.hpp"
#include "design/lmi/structural_checks.hpp"

namespace rotorforge::observer {

namespace {

// Conditions that make the input itself wrong (exit 2) rather than the problem unsolvable.
void require_valid_parameters(const ObserverProblem& p, const std::vector<Condition>& structural) {
  for (const auto& c : structural) {
    if (c.passed) continue;
    if (c.name == "dimensions") throw InputError("", 0, "observer", c.explanation);
    if (c.name == "gamma_positive_definite")
      throw InputError("", 0, "observer.gamma", c.explanation);
    if (c.name == "sigma_positive") throw InputError("", 0, "observer.sigma", c.explanation);
  }
  const Objective& o = p.objective;
  if (!(o.decay_rate >= 0.0) || !std::isfinite(o.decay_rate))
    throw InputError("", 0, "observer.decay_rate", "must be a finite number >= 0");
  const PoleRegion& r = o.region;
  if (r.disk_center.has_value() != r.disk_radius.has_value())
    throw InputError("", 0, "observer.pole_region",
                     "a disk needs both disk_center and disk_radius");
  if (r.has_disk() &&
      (!std::isfinite(*r.disk_center) || !(*r.disk_radius > 0.0) || !std::isfinite(*r.disk_radius)))
    throw InputError("", 0, "observer.pole_region.disk_radius",
                     "the disk needs a finite center and a radius > 0");
  if (r.has_sector() && !(*r.sector_half_angle_deg > 0.0 && *r.sector_half_angle_deg < 90.0))
    throw InputError("", 0, "observer.pole_region.sector_half_angle_deg",
                     "must lie in (0, 90) degrees");
}

struct Attempt {
  lmi::Status status = lmi::Status::other_failure;
  ObserverGains gains;
  double value = 0.0;
  Certificate certificate;
  bool accepted() const { return lmi::has_solution(status) && certificate.passed; }
};

// One solve at decay rate alpha, scaled and certified.
Attempt attempt(const ObserverProblem& p, const std::vector<Condition>& structural, double alpha,
                const DesignOptions& o, ObserverDesign& acc) {
  const ObserverLmi m = build_observer_lmi(p, alpha);
  lmi::SolveOptions so;
  so.strict_margin = o.strict_margin;
  const lmi::Solution s = lmi::solve(m.problem, so);
  acc.solve_seconds += s.solve_seconds;
  acc.solver_calls += 1;
  if (o.on_solve) o.on_solve(acc.solver_calls, acc.solve_seconds);
  Attempt a;
  a.status = s.status;
  if (!s.ok()) return a;
  // The LMIs are homogeneous and the scale of (P, Y, F) sets the scale of Gamma F, the gain
  // the fault law applies. Scaling so that ||E^T P E|| = 1 (which the paper's P = I with
  // E = [0; 1] satisfies) gives Gamma the same meaning in every design.
  const Eigen::MatrixXd p0 = s.value(m.P);
  const Eigen::MatrixXd ete = p.E.transpose() * p0 * p.E;
  // The bounded real lemma is not homogeneous (its output term I fixes the scale of P), so an
  // H-infinity design is kept as solved.
  const double k =
      p.objective.kind == ObjectiveKind::hinf
          ? 1.0
          : 1.0 / Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(ete).eigenvalues().maxCoeff();
  a.gains.P = k * p0;
  a.gains.Y = k * s.value(m.Y);
  a.gains.F = k * s.value(m.F);
  if (p.objective.kind == ObjectiveKind::decay_rate) a.value = alpha;
  if (m.t) a.value = k * s.value(*m.t)(0, 0);
  if (p.objective.kind == ObjectiveKind::hinf) a.value = std::sqrt(std::max(0.0, a.value));  // gamma
  a.certificate = certify(p, structural, a.gains, a.value, o.tolerances);
  return a;
}

[[noreturn]] void reject(const ObserverProblem& p, const Attempt& a, double alpha) {
  if (lmi::has_solution(a.status))
    throw NoSolution("certificate", a.certificate.first_failure + ": " + a.certificate.reason);
  std::string what = p.law == Law::adaptive ? "Theorem 4.1 (51)" : "the fast law's condition";
  if (alpha > 0.0) {
    std::ostringstream rate;
    rate << alpha;
    what += " with decay rate " + rate.str() + "/s";
  }
  if (p.objective.region.has_disk() || p.objective.region.has_sector())
    what += " inside the pole region";
  throw NoSolution("lmi", what + " has no solution (solver: " + lmi::status_name(a.status) + ", " +
                              lmi::status_meaning(a.status) + ")");
}

// The largest certified alpha in [lo, hi) by bisection; `best` holds the certified one at lo.
Attempt maximise_decay_rate(const ObserverProblem& p, const std::vector<Condition>& structural, double lo,
                            double hi, Attempt best, const DesignOptions& o, ObserverDesign& acc) {
  for (int step = 0; step < o.max_bisection_steps && hi - lo > o.bisection_tolerance * hi; ++step) {
    const double mid = 0.5 * (lo + hi);
    Attempt a = attempt(p, structural, mid, o, acc);
    if (a.accepted()) {
      lo = mid;
      best = std::move(a);
    } else {
      hi = mid;
    }
  }
  return best;
}

}  // namespace

ObserverDesign design_observer(const ObserverProblem& problem, const DesignOptions& options) {
  const std::vector<Condition> structural = structural_conditions(problem);
  require_valid_parameters(problem, structural);
  for (const auto& c : structural)
    if (!c.passed) throw NoSolution("lmi", c.name + ": " + c.explanation);

  ObserverDesign d;
  d.problem = problem;
  const Objective& obj = problem.objective;
  const double alpha0 = obj.decay_rate;  // a constraint for every objective
  Attempt best = attempt(problem, structural, alpha0, options, d);
  if (!best.accepted()) reject(problem, best, alpha0);
  if (obj.kind == ObjectiveKind::decay_rate && obj.region.has_disk()) {
    // Inside the disk |z - c| < r every pole has Re z > c - r, so alpha < r - c.
    const double hi = *obj.region.disk_radius - *obj.region.disk_center;
    if (hi > alpha0) best = maximise_decay_rate(problem, structural, alpha0, hi, std::move(best), options, d);
  }
  d.P = best.gains.P;
  d.Y = best.gains.Y;
  d.F = best.gains.F;
  d.L = d.P.ldlt().solve(d.Y);  // (52)
  d.objective_value = best.value;
  d.certificate = best.certificate;
  return d;
}

}  // namespace rotorforge::observer
