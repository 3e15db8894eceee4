// The checks that decide, before any LMI is solved, whether Theorem 4.1 can have a solution
// at all, each with its reason in plain words:
//   dimensions      A n x n, B n x m, C p x n, E n x r, Gamma r x r
//   parameters      Gamma symmetric positive definite; sigma > 0 for the fast law
//   rank(E) = r     every fault direction moves the state
//   rank(CE) = rank(E)   needed for E^T P = F C with P > 0: E^T P E = F (C E) must then be
//                   positive definite, so C E must keep E's rank
//   detectability   every mode of A with Re >= 0 is observable from y (PBH test), else no L
//                   makes A - L C stable and (51) is infeasible
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "design/lmi/condition.hpp"
#include "design/lmi/observer_problem.hpp"

namespace rotorforge::observer {

// Numerical rank with a threshold relative to the largest singular value.
int numerical_rank(const Eigen::MatrixXd& m, double relative_tolerance = 1e-9);

// The structural conditions in the order above. When the dimensions are inconsistent only the
// "dimensions" condition is returned (the others cannot be evaluated).
std::vector<Condition> structural_conditions(const ObserverProblem& problem);

}  // namespace rotorforge::observer
