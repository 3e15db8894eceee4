// The CSDP backend (Debian libsdp-dev, CSDP 6.2). csdp_backend.cpp is the only file that
// includes CSDP's headers: they declare C functions with generic names (sdp, chol, ...).
#pragma once

#include <Eigen/Dense>

#include "design/lmi/standard_form.hpp"

namespace rotorforge::lmi {

// CSDP's parameters, set explicitly so that a param.csdp file in the working directory cannot
// change a design. The tolerances are CSDP's defaults. The step fractions are not:
// CSDP's 0.90 / 0.97 (how close to the edge of the cone a step may go) are made for large,
// badly scaled SDPs; the observer LMIs are small (blocks of 2 to 28 rows), and going to 0.999
// of the way to the edge saves iterations: on the bench set (bench/bench_lmi.cpp) 12 -> 10 on
// the gain-bounded take-off problem, 16 -> 15 on the 12-state one, 56 -> 54 over a decay-rate
// bisection, never more. A solve that ends in numerical trouble with them is repeated with
// CSDP's own fractions (solve.cpp, csdp_defaults()).
struct CsdpSettings {
  int max_iterations = 100;
  double axtol = 1e-8;   // primal feasibility tolerance
  double atytol = 1e-8;  // dual feasibility tolerance
  double objtol = 1e-8;  // relative duality gap tolerance
  double min_step_fraction = 0.90;
  double max_step_fraction = 0.999;
};

// CSDP's own parameters (its param.csdp defaults), the fallback of solve().
CsdpSettings csdp_defaults();

struct CsdpResult {
  int code = -1;      // CSDP's return code (see solver_status.hpp)
  Eigen::VectorXd z;  // the reduced unknowns (CSDP's dual vector y)
  double primal_objective = 0.0;
  double dual_objective = 0.0;
};

// Needs at least one block and one unknown, and every unknown in some block (which
// to_standard_form guarantees). Prints nothing.
CsdpResult solve_with_csdp(const StandardForm& sf, const CsdpSettings& settings);

}  // namespace rotorforge::lmi
