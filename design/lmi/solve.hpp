// Solving a Problem: reduction to standard form, the CSDP backend, and the way back to the
// problem's unknowns.
#pragma once

#include <Eigen/Dense>

#include "design/lmi/csdp_backend.hpp"
#include "design/lmi/problem.hpp"
#include "design/lmi/solver_status.hpp"

namespace rotorforge::lmi {

struct SolveOptions {
  // Strict constraints lhs < 0 are solved as lhs <= -strict_margin I (and > 0 as >= margin I).
  double strict_margin = 1e-6;
  CsdpSettings csdp;
  // When CSDP stops in numerical trouble (neither an answer nor an infeasibility verdict)
  // with `csdp`, solve again with `fallback` (CSDP's own parameters).
  bool retry_on_trouble = true;
  CsdpSettings fallback = csdp_defaults();
};

struct Solution {
  Status status = Status::other_failure;
  Eigen::VectorXd x;       // every unknown of the problem (empty without a solution)
  double objective = 0.0;  // the objective as posed (maximised ones not negated)
  double solve_seconds = 0.0;
  bool retried = false;    // the answer is the fallback's (SolveOptions::retry_on_trouble)

  bool ok() const { return has_solution(status); }
  Eigen::MatrixXd value(const MatrixVar& v) const { return AffineExpr(v).value(x); }
  Eigen::MatrixXd value(const AffineExpr& e) const { return e.value(x); }
};

Solution solve(const Problem& problem, const SolveOptions& options = {});

}  // namespace rotorforge::lmi
