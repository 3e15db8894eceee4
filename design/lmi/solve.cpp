#include "design/lmi/solve.hpp"

#include <Eigen/Eigenvalues>
#include <chrono>

#include "design/lmi/standard_form.hpp"

namespace rotorforge::lmi {

namespace {

// CSDP stopped without an answer and without proving the LMIs infeasible (or the objective
// unbounded): another run with other step fractions may get through.
bool numerical_trouble(Status s) {
  return s != Status::success && s != Status::primal_infeasible && s != Status::dual_infeasible;
}

// With no unknown left after elimination the constraints are constant matrices: check them.
bool constant_blocks_hold(const StandardForm& sf) {
  for (const auto& b : sf.blocks) {
    const Eigen::MatrixXd g = Eigen::Map<const Eigen::MatrixXd>(b.constant.data(), b.size, b.size);
    const Eigen::MatrixXd sym = 0.5 * (g + g.transpose());
    const double scale = 1.0 + sym.cwiseAbs().maxCoeff();
    if (Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(sym).eigenvalues().minCoeff() <
        -1e-12 * scale)
      return false;
  }
  return true;
}

}  // namespace

Solution solve(const Problem& problem, const SolveOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Solution sol;
  const StandardForm sf = to_standard_form(problem, options.strict_margin);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(sf.unknowns());
  if (!sf.equalities_consistent) {
    sol.status = Status::inconsistent_equalities;
  } else if (sf.unbounded) {
    sol.status = Status::unbounded_direction;
  } else if (sf.unknowns() == 0 || sf.blocks.empty()) {
    // Nothing for a solver: either all unknowns are fixed by the equalities, or there are
    // no constraints (then the cost is 0 on the kept unknowns and z = 0 is optimal).
    sol.status = constant_blocks_hold(sf) ? Status::success : Status::dual_infeasible;
  } else {
    CsdpResult r = solve_with_csdp(sf, options.csdp);
    if (options.retry_on_trouble && numerical_trouble(status_from_csdp(r.code))) {
      r = solve_with_csdp(sf, options.fallback);
      sol.retried = true;
    }
    sol.status = status_from_csdp(r.code);
    z = r.z;
  }
  if (sol.ok()) {
    sol.x = sf.x0 + sf.N * z;
    const double c = problem.cost().value(sol.x)(0, 0);
    sol.objective = problem.maximising() ? -c : c;
  }
  sol.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return sol;
}

}  // namespace rotorforge::lmi
