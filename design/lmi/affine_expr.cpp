#include "design/lmi/affine_expr.hpp"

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

AffineExpr::AffineExpr(const Eigen::MatrixXd& constant) : constant_(constant) {}

AffineExpr::AffineExpr(const MatrixVar& var)
    : constant_(Eigen::MatrixXd::Zero(var.rows(), var.cols())) {
  for (int k = 0; k < var.scalar_count(); ++k) terms_.emplace(var.first() + k, var.basis(k));
}

AffineExpr AffineExpr::zeros(int rows, int cols) {
  return AffineExpr(Eigen::MatrixXd::Zero(rows, cols));
}

AffineExpr AffineExpr::identity(int n) { return AffineExpr(Eigen::MatrixXd::Identity(n, n)); }

Eigen::MatrixXd AffineExpr::value(const Eigen::VectorXd& x) const {
  Eigen::MatrixXd v = constant_;
  for (const auto& [j, m] : terms_) {
    if (j >= x.size()) throw std::out_of_range("lmi: value() needs every unknown of the problem");
    v += x(j) * m;
  }
  return v;
}

AffineExpr AffineExpr::transpose() const {
  Terms t;
  for (const auto& [j, m] : terms_) t.emplace(j, m.transpose());
  return AffineExpr(constant_.transpose(), std::move(t));
}

void AffineExpr::require_same_shape(const AffineExpr& other, const char* op) const {
  if (rows() != other.rows() || cols() != other.cols())
    throw std::invalid_argument(std::string("lmi: ") + op + " of " + shape(rows(), cols()) +
                                " and " + shape(other.rows(), other.cols()));
}

AffineExpr& AffineExpr::operator+=(const AffineExpr& other) {
  require_same_shape(other, "sum");
  constant_ += other.constant_;
  for (const auto& [j, m] : other.terms_) {
    auto it = terms_.find(j);
    if (it == terms_.end())
      terms_.emplace(j, m);
    else
      it->second += m;
  }
  return *this;
}

AffineExpr& AffineExpr::operator-=(const AffineExpr& other) { return *this += -other; }

AffineExpr& AffineExpr::operator*=(double s) {
  constant_ *= s;
  for (auto& [j, m] : terms_) m *= s;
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
  AffineExpr::Terms t;
  for (const auto& [j, m] : e.terms_) t.emplace(j, left * m);
  return AffineExpr(left * e.constant_, std::move(t));
}

AffineExpr operator*(const AffineExpr& e, const Eigen::MatrixXd& right) {
  if (e.cols() != right.rows())
    throw std::invalid_argument("lmi: product of " + shape(e.rows(), e.cols()) + " and " +
                                shape(int(right.rows()), int(right.cols())));
  AffineExpr::Terms t;
  for (const auto& [j, m] : e.terms_) t.emplace(j, m * right);
  return AffineExpr(e.constant_ * right, std::move(t));
}

AffineExpr He(const AffineExpr& m) {
  if (m.rows() != m.cols()) throw std::invalid_argument("lmi: He() of a non-square expression");
  return m + m.transpose();
}

AffineExpr scaled(const AffineExpr& scalar, const Eigen::MatrixXd& m) {
  if (scalar.rows() != 1 || scalar.cols() != 1)
    throw std::invalid_argument("lmi: scaled() needs a 1x1 expression, got " +
                                shape(scalar.rows(), scalar.cols()));
  AffineExpr::Terms t;
  for (const auto& [j, c] : scalar.terms_) t.emplace(j, c(0, 0) * m);
  return AffineExpr(scalar.constant_(0, 0) * m, std::move(t));
}

AffineExpr block(const std::vector<std::vector<AffineExpr>>& rows) {
  if (rows.empty() || rows.front().empty()) throw std::invalid_argument("lmi: empty block matrix");
  const std::size_t ncols = rows.front().size();
  std::vector<int> heights, widths;
  for (const auto& r : rows) {
    if (r.size() != ncols) throw std::invalid_argument("lmi: ragged block matrix");
    heights.push_back(r.front().rows());
  }
  for (const auto& e : rows.front()) widths.push_back(e.cols());
  int total_rows = 0, total_cols = 0;
  for (int h : heights) total_rows += h;
  for (int w : widths) total_cols += w;

  Eigen::MatrixXd constant = Eigen::MatrixXd::Zero(total_rows, total_cols);
  AffineExpr::Terms terms;
  int r0 = 0;
  for (std::size_t bi = 0; bi < rows.size(); ++bi) {
    int c0 = 0;
    for (std::size_t bj = 0; bj < ncols; ++bj) {
      const AffineExpr& e = rows[bi][bj];
      if (e.rows() != heights[bi] || e.cols() != widths[bj])
        throw std::invalid_argument("lmi: block (" + std::to_string(bi) + ", " +
                                    std::to_string(bj) + ") is " + shape(e.rows(), e.cols()) +
                                    ", expected " + shape(heights[bi], widths[bj]));
      constant.block(r0, c0, e.rows(), e.cols()) = e.constant_;
      for (const auto& [j, m] : e.terms_) {
        auto it = terms.find(j);
        if (it == terms.end())
          it = terms.emplace(j, Eigen::MatrixXd::Zero(total_rows, total_cols)).first;
        it->second.block(r0, c0, e.rows(), e.cols()) = m;
      }
      c0 += widths[bj];
    }
    r0 += heights[bi];
  }
  return AffineExpr(std::move(constant), std::move(terms));
}

AffineExpr symmetric_block(const AffineExpr& a, const AffineExpr& b, const AffineExpr& d) {
  return block({{a, b}, {b.transpose(), d}});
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
