// The form a Problem is handed to an SDP backend in:
//     minimise  cost^T z   subject to   G_b(z) = G_b0 + sum_i z_i G_bi >= 0  for every block b,
// in reduced unknowns z, with the problem's unknowns recovered as x = x0 + N z.
//
// The equalities are eliminated here (x0 solves them, N spans their null space) rather than
// written as pairs of opposite inequalities: such a pair leaves the SDP without a strictly
// feasible point, which interior-point solvers such as CSDP handle poorly, and elimination
// also makes the problem smaller. Theorem 4.1's E^T P = F C (eq. 51) is such an equality.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "design/lmi/problem.hpp"

namespace rotorforge::lmi {

struct LmiBlock {
  std::string name;              // the Constraint's name
  int size = 0;                  // the block is size x size
  Eigen::VectorXd constant;      // vec(G_b0), column-major, size*size entries
  Eigen::MatrixXd coefficients;  // column i is vec(G_bi)
};

struct StandardForm {
  std::vector<LmiBlock> blocks;
  Eigen::VectorXd cost;  // over z
  Eigen::VectorXd x0;    // x = x0 + N z
  Eigen::MatrixXd N;
  // The equalities have a solution (else the problem is infeasible before any SDP is solved).
  bool equalities_consistent = true;
  double equality_residual = 0.0;  // ||G x0 - h|| / (1 + ||h||)
  // Some direction of x lowers the cost without entering any constraint.
  bool unbounded = false;

  int unknowns() const { return static_cast<int>(cost.size()); }
};

// strict_margin: a strict constraint lhs < 0 becomes -lhs - strict_margin I >= 0, and lhs > 0
// becomes lhs - strict_margin I >= 0.
StandardForm to_standard_form(const Problem& problem, double strict_margin);

}  // namespace rotorforge::lmi
