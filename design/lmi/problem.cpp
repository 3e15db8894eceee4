#include "design/lmi/problem.hpp"

#include <stdexcept>

namespace rotorforge::lmi {

namespace {

void require_zero(double zero) {
  if (zero != 0.0)
    throw std::invalid_argument("lmi: compare an expression with 0 or with another expression");
}

// Asymmetry beyond rounding is a mistake in how the LMI was written, not a solver matter.
void require_symmetric(const AffineExpr& e, const std::string& name) {
  if (e.rows() != e.cols() || e.rows() == 0)
    throw std::invalid_argument("lmi: constraint '" + name + "' is not square or is empty");
  auto asymmetric = [](const Eigen::MatrixXd& m) {
    const double scale = 1.0 + m.cwiseAbs().maxCoeff();
    return (m - m.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale;
  };
  bool bad = asymmetric(e.constant());
  for (int t = 0; t < e.term_count(); ++t) bad = bad || asymmetric(e.coefficient(t));
  if (bad) throw std::invalid_argument("lmi: constraint '" + name + "' is not symmetric");
}

}  // namespace

Constraint operator<(AffineExpr lhs, double zero) {
  require_zero(zero);
  return Constraint{std::move(lhs), -1, true, ""};
}
Constraint operator<=(AffineExpr lhs, double zero) {
  require_zero(zero);
  return Constraint{std::move(lhs), -1, false, ""};
}
Constraint operator>(AffineExpr lhs, double zero) {
  require_zero(zero);
  return Constraint{std::move(lhs), +1, true, ""};
}
Constraint operator>=(AffineExpr lhs, double zero) {
  require_zero(zero);
  return Constraint{std::move(lhs), +1, false, ""};
}
Constraint operator<(const AffineExpr& lhs, const AffineExpr& rhs) { return lhs - rhs < 0.0; }
Constraint operator<=(const AffineExpr& lhs, const AffineExpr& rhs) { return lhs - rhs <= 0.0; }
Constraint operator>(const AffineExpr& lhs, const AffineExpr& rhs) { return lhs - rhs > 0.0; }
Constraint operator>=(const AffineExpr& lhs, const AffineExpr& rhs) { return lhs - rhs >= 0.0; }
Equality operator==(const AffineExpr& lhs, const AffineExpr& rhs) {
  return Equality{lhs - rhs, ""};
}

MatrixVar Problem::add_variable(int rows, int cols, bool symmetric, std::string name) {
  if (rows <= 0 || cols <= 0)
    throw std::invalid_argument("lmi: variable " + name + " has no entries");
  MatrixVar v(scalar_count_, rows, cols, symmetric, std::move(name));
  scalar_count_ += v.scalar_count();
  variables_.push_back(v);
  return v;
}

MatrixVar Problem::symmetric(int n, std::string name) {
  return add_variable(n, n, true, std::move(name));
}

MatrixVar Problem::full(int rows, int cols, std::string name) {
  return add_variable(rows, cols, false, std::move(name));
}

void Problem::add(Constraint c, std::string name) {
  require_symmetric(c.lhs, name);
  c.name = std::move(name);
  constraints_.push_back(std::move(c));
}

void Problem::add(Equality e, std::string name) {
  e.name = std::move(name);
  equalities_.push_back(std::move(e));
}

void Problem::minimise(const AffineExpr& objective) {
  if (objective.rows() != 1 || objective.cols() != 1)
    throw std::invalid_argument("lmi: the objective must be a 1x1 expression");
  cost_ = objective;
  maximising_ = false;
}

void Problem::maximise(const AffineExpr& objective) {
  minimise(-objective);
  maximising_ = true;
}

}  // namespace rotorforge::lmi
