// The outcome of an SDP solve, named after CSDP's return codes (CSDP 6 user's guide) plus
// the outcomes decided before any solver runs.
//
// The LMI problem is posed as CSDP's *dual* (see csdp_backend.cpp), so "dual infeasible"
// means the LMIs have no solution and "primal infeasible" means the objective is unbounded.
#pragma once

#include <string>

namespace rotorforge::lmi {

enum class Status {
  success = 0,              // CSDP 0
  primal_infeasible = 1,    // CSDP 1: objective unbounded below
  dual_infeasible = 2,      // CSDP 2: the LMIs are infeasible
  partial = 3,              // CSDP 3: solved to reduced accuracy
  max_iterations = 4,       // CSDP 4
  stuck_primal = 5,         // CSDP 5: stuck at the edge of primal feasibility
  stuck_dual = 6,           // CSDP 6: stuck at the edge of dual feasibility
  no_progress = 7,          // CSDP 7
  singular = 8,             // CSDP 8: X, Z or O singular
  not_finite = 9,           // CSDP 9: NaN or Inf met
  other_failure = 10,       // any other CSDP code
  inconsistent_equalities,  // the linear equalities have no solution
  unbounded_direction,      // an unknown with a cost appears in no constraint
};

// CSDP return code -> Status.
Status status_from_csdp(int code);
// "success", "dual infeasible", ... (stable names for JSON and messages).
std::string status_name(Status s);
// One sentence in terms of the LMI problem.
std::string status_meaning(Status s);
// A point is returned that the certificate may accept (success or partial accuracy).
bool has_solution(Status s);

}  // namespace rotorforge::lmi
