// Affine matrix expressions in matrix decision variables: the language the observer LMIs of
// Section IV (Theorem 4.1, eq. 51) and their objectives are written in.
//
// Every expression is stored fully expanded in the scalar unknowns x_j of a Problem,
//     expr(x) = M_0 + sum_j x_j M_j,
// so a product A * X * B with constant A, B is exact and cheap: it multiplies M_0 and every
// M_j. Only one factor of a product may contain unknowns, which is what keeps it affine.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace rotorforge::lmi {

// A matrix of unknowns owned by a Problem; a cheap handle (it copies by value).
//   symmetric n x n: n(n+1)/2 unknowns, one per entry (i, j) with i <= j;
//   full r x c:      r c unknowns, column-major.
class MatrixVar {
 public:
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  bool symmetric() const { return symmetric_; }
  const std::string& name() const { return name_; }
  // Index of the first scalar unknown and how many there are.
  int first() const { return first_; }
  int scalar_count() const { return symmetric_ ? rows_ * (rows_ + 1) / 2 : rows_ * cols_; }
  // The unknown behind entry (i, j); for a symmetric variable (i, j) and (j, i) share one.
  int index(int i, int j) const;
  // The matrix d X / d x_index for the k-th unknown of this variable (k in [0, scalar_count)).
  Eigen::MatrixXd basis(int k) const;

 private:
  friend class Problem;
  MatrixVar(int first, int rows, int cols, bool symmetric, std::string name)
      : first_(first), rows_(rows), cols_(cols), symmetric_(symmetric), name_(std::move(name)) {}
  int first_;
  int rows_;
  int cols_;
  bool symmetric_;
  std::string name_;
};

class AffineExpr {
 public:
  // A constant matrix (explicit: an implicit one would make every Eigen product in reach
  // ambiguous).
  explicit AffineExpr(const Eigen::MatrixXd& constant);
  // The variable itself.
  AffineExpr(const MatrixVar& var);  // NOLINT(google-explicit-constructor)
  static AffineExpr zeros(int rows, int cols);
  static AffineExpr identity(int n);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  auto constant() const { return blocks_.leftCols(cols_); }
  // The unknowns the expression depends on, ascending; term t is x_unknown(t) coefficient(t).
  int term_count() const { return static_cast<int>(unknowns_.size()); }
  int unknown(int t) const { return unknowns_[static_cast<std::size_t>(t)]; }
  auto coefficient(int t) const { return blocks_.middleCols((t + 1) * cols_, cols_); }
  bool is_constant() const { return unknowns_.empty(); }

  // The expression's value at the unknowns x (x covers the whole Problem).
  Eigen::MatrixXd value(const Eigen::VectorXd& x) const;
  AffineExpr transpose() const;

  AffineExpr& operator+=(const AffineExpr& other);
  AffineExpr& operator-=(const AffineExpr& other);
  AffineExpr& operator*=(double s);

  friend AffineExpr operator*(const Eigen::MatrixXd& left, const AffineExpr& e);
  friend AffineExpr operator*(const AffineExpr& e, const Eigen::MatrixXd& right);

 private:
  AffineExpr(int rows, int cols, std::vector<int> unknowns);
  void require_same_shape(const AffineExpr& other, const char* op) const;
  auto constant_block() { return blocks_.leftCols(cols_); }
  auto coefficient_block(int t) { return blocks_.middleCols((t + 1) * cols_, cols_); }
  // [M_0 | M_1 | ... | M_m] side by side, rows x cols (m + 1): one allocation per
  // expression (a matrix per term was most of the cost of writing the observer LMIs down),
  // and a product with a constant on the left is one matrix product.
  int rows_ = 0;
  int cols_ = 0;
  std::vector<int> unknowns_;
  Eigen::MatrixXd blocks_;
  friend AffineExpr scaled(const AffineExpr& scalar, const Eigen::MatrixXd& m);
  friend AffineExpr block_of(const std::vector<std::vector<const AffineExpr*>>& rows);
};

AffineExpr operator+(AffineExpr a, const AffineExpr& b);
AffineExpr operator-(AffineExpr a, const AffineExpr& b);
AffineExpr operator-(AffineExpr a);
AffineExpr operator*(double s, AffineExpr e);
AffineExpr operator*(AffineExpr e, double s);
AffineExpr operator*(const Eigen::MatrixXd& left, const AffineExpr& e);
AffineExpr operator*(const AffineExpr& e, const Eigen::MatrixXd& right);

// He(M) = M + M^T, the symmetric part that appears in every Lyapunov inequality.
AffineExpr He(const AffineExpr& m);
// s * M for a 1x1 expression s (e.g. a decision scalar t) and a constant matrix M.
AffineExpr scaled(const AffineExpr& scalar, const Eigen::MatrixXd& m);
// A block matrix; every block in a block row has the same rows, in a block column the same
// columns.
AffineExpr block(const std::vector<std::vector<AffineExpr>>& rows);
// The symmetric 2x2 block matrix [[a, b], [b^T, d]] (the "*" of the LMI literature).
AffineExpr symmetric_block(const AffineExpr& a, const AffineExpr& b, const AffineExpr& d);
// trace(M), a 1x1 expression.
AffineExpr trace(const AffineExpr& m);

}  // namespace rotorforge::lmi
