// Designing the fault-estimation observer: Theorem 4.1 (51) or the fast law's condition, with
// the chosen objective, solved with the LMI layer and accepted only with a passing certificate.
#pragma once

#include <functional>

#include <Eigen/Dense>

#include "design/lmi/certificate.hpp"
#include "design/lmi/observer_problem.hpp"

namespace rotorforge::observer {

struct ObserverDesign {
  ObserverProblem problem;
  // Scaled so that ||E^T P E|| = 1 (see design_observer.cpp), as the paper's P = I is; an
  // hinf design as solved (the bounded real lemma fixes the scale).
  Eigen::MatrixXd P, Y, F, L;
  // decay_rate: the alpha certified; min_gain: the bound t on ||Y||; hinf: the L2 gain gamma
  // from measurement noise to e_x (design_lmis.hpp); feasibility: 0.
  double objective_value = 0.0;
  double solve_seconds = 0.0;  // every LMI solve together (bisection included)
  int solver_calls = 0;
  Certificate certificate;

  // The gain of the fault law: df^/dt = -Gamma F e_y (49).
  Eigen::MatrixXd gamma_f() const { return problem.Gamma * F; }
};

struct DesignOptions {
  // Strict LMIs are solved with this margin, relative to the normalisation P >= I: far above
  // CSDP's 1e-8 accuracy, far below the O(1) entries of a normalised solution.
  double strict_margin = 1e-4;
  // The decay-rate bisection stops when the bracket is this small relative to alpha.
  double bisection_tolerance = 1e-3;
  int max_bisection_steps = 40;
  CertificateTolerances tolerances;
  // Called after every solver call with the calls and the solver seconds so far (progress
  // output of long solves; may be empty).
  std::function<void(int calls, double seconds)> on_solve;
};

// Throws InputError for inconsistent sizes or parameters (Gamma, sigma, the objective's
// numbers), NoSolution("lmi", reason) when a structural condition fails or the LMIs are
// infeasible, and NoSolution("certificate", reason) when the solver's answer fails the
// certificate.
ObserverDesign design_observer(const ObserverProblem& problem, const DesignOptions& options = {});

}  // namespace rotorforge::observer
