// An LMI problem: matrix unknowns, definiteness constraints on symmetric affine expressions,
// linear equalities, and one linear objective.
//
//   problem.add(He(P * A - Y * C) < 0.0, "lyapunov");   // strict: becomes <= -margin I
//   problem.add(P >= AffineExpr::identity(n), "normalisation");
//   problem.add(E.transpose() * P == F * C, "coupling");
//   problem.minimise(t);
#pragma once

#include <string>
#include <vector>

#include "design/lmi/affine_expr.hpp"

namespace rotorforge::lmi {

// lhs < 0, lhs <= 0 (sign = -1) or lhs > 0, lhs >= 0 (sign = +1), lhs symmetric.
struct Constraint {
  AffineExpr lhs;
  int sign;     // -1: negative (semi)definite, +1: positive (semi)definite
  bool strict;  // strict ones are solved with a margin: lhs <= -margin I or lhs >= margin I
  std::string name;
};

// lhs == 0 entrywise (any shape).
struct Equality {
  AffineExpr lhs;
  std::string name;
};

// The right-hand side of a comparison with a number must be 0: an LMI compares with the zero
// matrix, and a nonzero number has no unambiguous matrix meaning.
Constraint operator<(AffineExpr lhs, double zero);
Constraint operator<=(AffineExpr lhs, double zero);
Constraint operator>(AffineExpr lhs, double zero);
Constraint operator>=(AffineExpr lhs, double zero);
Constraint operator<(const AffineExpr& lhs, const AffineExpr& rhs);
Constraint operator<=(const AffineExpr& lhs, const AffineExpr& rhs);
Constraint operator>(const AffineExpr& lhs, const AffineExpr& rhs);
Constraint operator>=(const AffineExpr& lhs, const AffineExpr& rhs);
Equality operator==(const AffineExpr& lhs, const AffineExpr& rhs);

class Problem {
 public:
  MatrixVar symmetric(int n, std::string name);
  MatrixVar full(int rows, int cols, std::string name);
  MatrixVar scalar(std::string name) { return full(1, 1, std::move(name)); }

  // Adds a definiteness constraint; lhs must be square and symmetric.
  void add(Constraint c, std::string name);
  void add(Equality e, std::string name);
  // A 1x1 expression; the default objective is 0 (a feasibility problem).
  void minimise(const AffineExpr& objective);
  void maximise(const AffineExpr& objective);

  int scalar_count() const { return scalar_count_; }
  const std::vector<MatrixVar>& variables() const { return variables_; }
  const std::vector<Constraint>& constraints() const { return constraints_; }
  const std::vector<Equality>& equalities() const { return equalities_; }
  // The expression that is minimised (a maximised objective is stored negated).
  const AffineExpr& cost() const { return cost_; }
  bool maximising() const { return maximising_; }

 private:
  MatrixVar add_variable(int rows, int cols, bool symmetric, std::string name);
  int scalar_count_ = 0;
  std::vector<MatrixVar> variables_;
  std::vector<Constraint> constraints_;
  std::vector<Equality> equalities_;
  AffineExpr cost_ = AffineExpr::zeros(1, 1);
  bool maximising_ = false;
};

}  // namespace rotorforge::lmi
