// The CSDP backend (Debian libsdp-dev, CSDP 6.2). csdp_backend.cpp is the only file that
// includes CSDP's headers: they declare C functions with generic names (sdp, chol, ...).
#pragma once

#include <Eigen/Dense>

#include "design/lmi/standard_form.hpp"

namespace rotorforge::lmi {

// CSDP's own defaults (param.csdp), set explicitly so that a param.csdp file in the working
// directory cannot change a design.
struct CsdpSettings {
  int max_iterations = 100;
  double axtol = 1e-8;   // primal feasibility tolerance
  double atytol = 1e-8;  // dual feasibility tolerance
  double objtol = 1e-8;  // relative duality gap tolerance
};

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
