#include "design/lmi/affine_expr.hpp"

#include <algorithm>
#include <iterator>
#include <numeric>
#include <stdexcept>

namespace rotorforge::lmi {

namespace {
std::string shape(int r, int c) { return std::to_string(r) + "x" + std::to_string(c); }
}  // namespace

int MatrixVar::index(int i, int j) const {
  if (i < 0 || j < 0 || i >= rows_ || j >= cols_)
    throw std::out_of_range("lmi: entry (" + std::to_string(i) + ", " + std::to_string(j) +
                            ") outside " + name_ + " " + shape(rows_, cols_));
  if (!symmetric_) return first_ + j * rows_ + i;
  if (i > j) std::swap(i, j);
  // Upper triangle stored column by column: column j holds rows 0..j.
  return first_ + j * (j + 1) / 2 + i;
}

Eigen::MatrixXd MatrixVar::basis(int k) const {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(rows_, cols_);
  if (!symmetric_) {
    m(k % rows_, k / rows_) = 1.0;
    return m;
  }
  int j = 0;
  while ((j + 1) * (j + 2) / 2 <= k) ++j;
  const int i = k - j * (j + 1) / 2;
  m(i, j) = 1.0;
  m(j, i) = 1.0;
  return m;
}

AffineExpr::AffineExpr(int rows, int cols, std::vector<int> unknowns)
    : rows_(rows),
      cols_(cols),
      unknowns_(std::move(unknowns)),
      blocks_(Eigen::MatrixXd::Zero(rows, cols * (static_cast<int>(unknowns_.size()) + 1))) {}

AffineExpr::AffineExpr(const Eigen::MatrixXd& constant)
    : rows_(static_cast<int>(constant.rows())),
      cols_(static_cast<int>(constant.cols())),
      blocks_(constant) {}

AffineExpr::AffineExpr(const MatrixVar& var) : rows_(var.rows()), cols_(var.cols()) {
  unknowns_.resize(static_cast<std::size_t>(var.scalar_count()));
  std::iota(unknowns_.begin(), unknowns_.end(), var.first());
  blocks_ = Eigen::MatrixXd::Zero(rows_, cols_ * (var.scalar_count() + 1));
  for (int k = 0; k < var.scalar_count(); ++k) coefficient_block(k) = var.basis(k);
}

AffineExpr AffineExpr::zeros(int rows, int cols) {
  return AffineExpr(Eigen::MatrixXd::Zero(rows, cols));
}

AffineExpr AffineExpr::identity(int n) { return AffineExpr(Eigen::MatrixXd::Identity(n, n)); }

Eigen::MatrixXd AffineExpr::value(const Eigen::VectorXd& x) const {
  Eigen::MatrixXd v = constant();
  for (int t = 0; t < term_count(); ++t) {
    if (unknown(t) >= x.size())
      throw std::out_of_range("lmi: value() needs every unknown of the problem");
    v += x(unknown(t)) * coefficient(t);
  }
  return v;
}

AffineExpr AffineExpr::transpose() const {
  AffineExpr out(cols_, rows_, unknowns_);
  out.constant_block() = constant().transpose();
  for (int t = 0; t < term_count(); ++t) out.coefficient_block(t) = coefficient(t).transpose();
  return out;
}

void AffineExpr::require_same_shape(const AffineExpr& other, const char* op) const {
  if (rows() != other.rows() || cols() != other.cols())
    throw std::invalid_argument(std::string("lmi: ") + op + " of " + shape(rows(), cols()) +
                                " and " + shape(other.rows(), other.cols()));
}

AffineExpr& AffineExpr::operator+=(const AffineExpr& other) {
  require_same_shape(other, "sum");
  if (unknowns_ == other.unknowns_) {  // e.g. He(Q) = Q + Q^T: no merging needed
    blocks_ += other.blocks_;
    return *this;
  }
  std::vector<int> merged;
  merged.reserve(unknowns_.size() + other.unknowns_.size());
  std::set_union(unknowns_.begin(), unknowns_.end(), other.unknowns_.begin(),
                 other.unknowns_.end(), std::back_inserter(merged));
  AffineExpr sum(rows_, cols_, std::move(merged));
  sum.constant_block() = constant() + other.constant();
  // Both term lists are ascending and subsets of the merged one: one pass places them.
  auto place = [&sum](const AffineExpr& e) {
    std::size_t to = 0;
    for (int t = 0; t < e.term_count(); ++t) {
      while (sum.unknowns_[to] != e.unknown(t)) ++to;
      sum.coefficient_block(static_cast<int>(to)) += e.coefficient(t);
    }
  };
  place(*this);
  place(other);
  *this = std::move(sum);
  return *this;
}

AffineExpr& AffineExpr::operator-=(const AffineExpr& other) { return *this += -other; }

AffineExpr& AffineExpr::operator*=(double s) {
  blocks_ *= s;
  return *this;
}

AffineExpr operator+(AffineExpr a, const AffineExpr& b) { return a += b; }
AffineExpr operator-(AffineExpr a, const AffineExpr& b) { return a -= b; }
AffineExpr operator-(AffineExpr a) { return a *= -1.0; }
AffineExpr operator*(double s, AffineExpr e) { return e *= s; }
AffineExpr operator*(AffineExpr e, double s) { return e *= s; }

AffineExpr operator*(const Eigen::MatrixXd& left, const AffineExpr& e) {
  if (left.cols() != e.rows())
    throw std::invalid_argument("lmi: product of " + shape(int(left.rows()), int(left.cols())) +
                                " and " + shape(e.rows(), e.cols()));
  AffineExpr out(static_cast<int>(left.rows()), e.cols(), e.unknowns_);
  out.blocks_.noalias() = left * e.blocks_;  // every M_j at once
  return out;
}

AffineExpr operator*(const AffineExpr& e, const Eigen::MatrixXd& right) {
  if (e.cols() != right.rows())
    throw std::invalid_argument("lmi: product of " + shape(e.rows(), e.cols()) + " and " +
                                shape(int(right.rows()), int(right.cols())));
  AffineExpr out(e.rows(), static_cast<int>(right.cols()), e.unknowns_);
  out.constant_block().noalias() = e.constant() * right;
  for (int t = 0; t < e.term_count(); ++t)
    out.coefficient_block(t).noalias() = e.coefficient(t) * right;
  return out;
}

AffineExpr He(const AffineExpr& m) {
  if (m.rows() != m.cols()) throw std::invalid_argument("lmi: He() of a non-square expression");
  return m + m.transpose();
}

AffineExpr scaled(const AffineExpr& scalar, const Eigen::MatrixXd& m) {
  if (scalar.rows() != 1 || scalar.cols() != 1)
    throw std::invalid_argument("lmi: scaled() needs a 1x1 expression, got " +
                                shape(scalar.rows(), scalar.cols()));
  AffineExpr out(static_cast<int>(m.rows()), static_cast<int>(m.cols()), scalar.unknowns_);
  out.constant_block() = scalar.constant()(0, 0) * m;
  for (int t = 0; t < scalar.term_count(); ++t)
    out.coefficient_block(t) = scalar.coefficient(t)(0, 0) * m;
  return out;
}

// block() on pointers, so that symmetric_block() need not copy its operands into rows.
AffineExpr block_of(const std::vector<std::vector<const AffineExpr*>>& rows) {
  if (rows.empty() || rows.front().empty()) throw std::invalid_argument("lmi: empty block matrix");
  const std::size_t ncols = rows.front().size();
  std::vector<int> heights, widths;
  for (const auto& r : rows) {
    if (r.size() != ncols) throw std::invalid_argument("lmi: ragged block matrix");
    heights.push_back(r.front()->rows());
  }
  for (const AffineExpr* e : rows.front()) widths.push_back(e->cols());
  int total_rows = 0, total_cols = 0;
  for (int h : heights) total_rows += h;
  for (int w : widths) total_cols += w;

  std::vector<int> unknowns, merged;
  for (std::size_t bi = 0; bi < rows.size(); ++bi) {
    for (std::size_t bj = 0; bj < ncols; ++bj) {
      const AffineExpr& e = *rows[bi][bj];
      if (e.rows() != heights[bi] || e.cols() != widths[bj])
        throw std::invalid_argument("lmi: block (" + std::to_string(bi) + ", " +
                                    std::to_string(bj) + ") is " + shape(e.rows(), e.cols()) +
                                    ", expected " + shape(heights[bi], widths[bj]));
      merged.clear();
      std::set_union(unknowns.begin(), unknowns.end(), e.unknowns_.begin(), e.unknowns_.end(),
                     std::back_inserter(merged));
      unknowns.swap(merged);
    }
  }
  AffineExpr out(total_rows, total_cols, std::move(unknowns));
  int r0 = 0;
  for (std::size_t bi = 0; bi < rows.size(); ++bi) {
    int c0 = 0;
    for (std::size_t bj = 0; bj < ncols; ++bj) {
      const AffineExpr& e = *rows[bi][bj];
      out.constant_block().block(r0, c0, e.rows(), e.cols()) = e.constant();
      std::size_t to = 0;
      for (int t = 0; t < e.term_count(); ++t) {
        while (out.unknowns_[to] != e.unknown(t)) ++to;
        out.coefficient_block(static_cast<int>(to)).block(r0, c0, e.rows(), e.cols()) =
            e.coefficient(t);
      }
      c0 += widths[bj];
    }
    r0 += heights[bi];
  }
  return out;
}

AffineExpr block(const std::vector<std::vector<AffineExpr>>& rows) {
  std::vector<std::vector<const AffineExpr*>> pointers;
  for (const auto& r : rows) {
    pointers.emplace_back();
    for (const auto& e : r) pointers.back().push_back(&e);
  }
  return block_of(pointers);
}

AffineExpr symmetric_block(const AffineExpr& a, const AffineExpr& b, const AffineExpr& d) {
  const AffineExpr bt = b.transpose();
  return block_of({{&a, &b}, {&bt, &d}});
}

AffineExpr trace(const AffineExpr& m) {
  if (m.rows() != m.cols()) throw std::invalid_argument("lmi: trace() of a non-square expression");
  const int n = m.rows();
  const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(n, n);
  AffineExpr t = AffineExpr::zeros(1, 1);
  for (int i = 0; i < n; ++i) t += Eigen::MatrixXd(id.row(i)) * m * Eigen::MatrixXd(id.col(i));
  return t;
}

}  // namespace rotorforge::lmi
