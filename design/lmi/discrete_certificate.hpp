// The certificate of the observer that runs: runtime/fault_observer.hpp discretises the
// observer exactly at the sample period h, so for a constant fault its estimation errors
// e = [e_x; e_f] obey e+ = Phi e with Phi = exp(h Ac) and
//     Ac = [[A - L' C, E], [-Ki C, 0]],  L' = L + E Kp,
// (Kp, Ki) = (0, Gamma F) for (49) and (Gamma F, sigma Gamma F) for the fast law. The
// continuous conditions of Theorem 4.1 say nothing about the fault error's own mode; these
// do, for the discrete system itself:
//   discrete_error_stable  spectral radius of Phi < 1
//   discrete_lyapunov      X = X^T > 0 with Phi^T X Phi - X < 0, X solving the Stein
//                          equation Phi^T X Phi - X = -I (Kronecker form), both recomputed
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "design/lmi/condition.hpp"
#include "design/lmi/observer_problem.hpp"

namespace rotorforge::observer {

// Ac above, (n + r) x (n + r).
Eigen::MatrixXd error_dynamics(const ObserverProblem& p, const Eigen::MatrixXd& F, const Eigen::MatrixXd& L);

// exp(h Ac) (Eigen's matrix exponential).
Eigen::MatrixXd discrete_error_map(const ObserverProblem& p, const Eigen::MatrixXd& F, const Eigen::MatrixXd& L,
                                   double h);

struct DiscreteMargins {
  double spectral_radius = 0.0;
  double lyapunov_max_eig = 0.0;  // of Phi^T X Phi - X, relative to ||X||
  double min_eig_X = 0.0;         // relative to ||X||
};

// Appends the two conditions for sample period h > 0; returns the margins.
DiscreteMargins discrete_conditions(const ObserverProblem& p, const Eigen::MatrixXd& F, const Eigen::MatrixXd& L,
                                    double h, double strict, std::vector<Condition>& out);

}  // namespace rotorforge::observer
