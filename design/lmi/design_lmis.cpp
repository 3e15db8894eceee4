#include "design/lmi/design_lmis.hpp"

#include <cmath>

#include "design/lmi/affine_expr.hpp"

namespace rotorforge::observer {


ObserverLmi build_observer_lmi(const ObserverProblem& p, double alpha) {
  using lmi::AffineExpr;
  const int n = static_cast<int>(p.A.rows());
  const int q = static_cast<int>(p.C.rows());
  const int r = static_cast<int>(p.E.cols());
  lmi::Problem prob;
  const lmi::MatrixVar P = prob.symmetric(n, "P");
  const lmi::MatrixVar Y = prob.full(n, q, "Y");
  const lmi::MatrixVar F = prob.full(r, q, "F");
  const AffineExpr Pe(P), Ye(Y), Fe(F);
  const AffineExpr Q = Pe * p.A - Ye * p.C;
  const AffineExpr HeQ = lmi::He(Q);

  prob.add(Pe >= AffineExpr::identity(n), "normalisation");
  prob.add(p.E.transpose() * Pe == Fe * p.C, "equality_51");
  if (p.law == Law::adaptive) {
    // With a decay rate alpha > 0 the decay-rate block below, He(Q) + 2 alpha P < 0 with
    // P >= I, implies (51)'s He(Q) < 0 with a margin of 2 alpha: the block would only make
    // the SDP larger (every interior-point iteration works on every block). The certificate
    // checks (51) itself either way.
    if (!(alpha > 0.0)) prob.add(HeQ < 0.0, "lyapunov_51");
  } else {
    const AffineExpr ete = p.E.transpose() * Pe * p.E;
    prob.add(lmi::symmetric_block(HeQ, -(Q.transpose() * p.E), -2.0 * p.sigma * ete) < 0.0,
             "fast_law_lmi");
  }

  const Objective& obj = p.objective;
  if (alpha > 0.0) prob.add(HeQ + 2.0 * alpha * Pe < 0.0, "decay_rate");
  if (obj.region.has_disk()) {
    const double c = *obj.region.disk_center, rad = *obj.region.disk_radius;
    prob.add(lmi::symmetric_block(-rad * Pe, Q - c * Pe, -rad * Pe) < 0.0, "disk");
  }
  if (obj.region.has_sector()) {
    const double th = *obj.region.sector_half_angle_deg * M_PI / 180.0;
    const AffineExpr skew = Q - Q.transpose();
    prob.add(
        lmi::symmetric_block(std::sin(th) * HeQ, std::cos(th) * skew, std::sin(th) * HeQ) < 0.0,
        "sector");
  }

  std::optional<lmi::MatrixVar> t;
  if (obj.kind == ObjectiveKind::min_gain) {
    t = prob.scalar("t");
    const AffineExpr te(*t);
    prob.add(lmi::symmetric_block(lmi::scaled(te, Eigen::MatrixXd::Identity(n, n)), Ye,
                                  lmi::scaled(te, Eigen::MatrixXd::Identity(q, q))) >= 0.0,
             "gain_bound");
    prob.minimise(te);
  }
  if (obj.kind == ObjectiveKind::hinf) {
    // The bounded real lemma of (48) with z = e_x (design_lmis.hpp); t is gamma^2.
    t = prob.scalar("t");
    const AffineExpr te(*t);
    prob.add(lmi::symmetric_block(HeQ + AffineExpr::identity(n), Ye,
                                  -lmi::scaled(te, Eigen::MatrixXd::Identity(q, q))) < 0.0,
             "hinf_brl");
    prob.minimise(te);
  }
  return ObserverLmi{std::move(prob), P, Y, F, t};
}

}  // namespace rotorforge::observer
