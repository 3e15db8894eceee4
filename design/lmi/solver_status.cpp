#include "design/lmi/solver_status.hpp"

namespace rotorforge::lmi {

Status status_from_csdp(int code) {
  if (code >= 0 && code <= 9) return static_cast<Status>(code);
  return Status::other_failure;
}

std::string status_name(Status s) {
  switch (s) {
    case Status::success:
      return "success";
    case Status::primal_infeasible:
      return "primal infeasible";
    case Status::dual_infeasible:
      return "dual infeasible";
    case Status::partial:
      return "partial success";
    case Status::max_iterations:
      return "maximum iterations reached";
    case Status::stuck_primal:
      return "stuck at edge of primal feasibility";
    case Status::stuck_dual:
      return "stuck at edge of dual feasibility";
    case Status::no_progress:
      return "lack of progress";
    case Status::singular:
      return "singular matrix";
    case Status::not_finite:
      return "NaN or Inf detected";
    case Status::other_failure:
      return "solver failure";
    case Status::inconsistent_equalities:
      return "inconsistent equalities";
    case Status::unbounded_direction:
      return "unbounded direction";
  }
  return "unknown";
}

std::string status_meaning(Status s) {
  switch (s) {
    case Status::success:
      return "the LMIs were solved to full accuracy";
    case Status::primal_infeasible:
      return "the objective is unbounded below on the LMIs";
    case Status::dual_infeasible:
      return "the LMIs have no solution";
    case Status::partial:
      return "the LMIs were solved to reduced accuracy";
    case Status::inconsistent_equalities:
      return "the linear equalities have no common solution";
    case Status::unbounded_direction:
      return "an unknown with a cost appears in no constraint, so the objective is unbounded";
    default:
      return "the solver stopped without an answer (numerical failure)";
  }
}

bool has_solution(Status s) { return s == Status::success || s == Status::partial; }

}  // namespace rotorforge::lmi
