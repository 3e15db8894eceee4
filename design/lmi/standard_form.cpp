#include "design/lmi/standard_form.hpp"

#include <Eigen/QR>
#include <vector>

namespace rotorforge::lmi {

namespace {

// Round-off left by the null-space product (1e-17 where a coefficient is structurally 0)
// would otherwise make every unknown appear in every block.
constexpr double kRelativeZero = 1e-13;
// An equality system whose least-squares residual exceeds this has no solution.
constexpr double kEqualityTolerance = 1e-9;

double max_abs(const Eigen::MatrixXd& m) { return m.size() == 0 ? 0.0 : m.cwiseAbs().maxCoeff(); }

template <class Derived>
Eigen::VectorXd vec(const Eigen::MatrixBase<Derived>& m) {
  return m.reshaped();  // column-major
}

// The equalities stacked as G x = h, one row per entry of each equality.
void stack_equalities(const Problem& p, Eigen::MatrixXd& g, Eigen::VectorXd& h) {
  int rows = 0;
  for (const auto& e : p.equalities()) rows += e.lhs.rows() * e.lhs.cols();
  g = Eigen::MatrixXd::Zero(rows, p.scalar_count());
  h = Eigen::VectorXd::Zero(rows);
  int r = 0;
  for (const auto& e : p.equalities()) {
    for (int j = 0; j < e.lhs.cols(); ++j) {
      for (int i = 0; i < e.lhs.rows(); ++i, ++r) {
        h(r) = -e.lhs.constant()(i, j);
        for (int t = 0; t < e.lhs.term_count(); ++t)
          g(r, e.lhs.unknown(t)) = e.lhs.coefficient(t)(i, j);
      }
    }
  }
}

// A column-pivoted QR whose rank is decided by an absolute tolerance, so that the second
// stage below, which works on what the first left over, judges round-off by the scale of the
// whole system rather than by its own (possibly round-off sized) entries.
Eigen::ColPivHouseholderQR<Eigen::MatrixXd> pivoted_qr(const Eigen::MatrixXd& m, double tol) {
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(m);
  qr.setThreshold(qr.maxPivot() > tol ? tol / qr.maxPivot() : 1.0);
  return qr;
}

struct Elimination {
  Eigen::VectorXd x0;
  Eigen::MatrixXd N;
};

// x = x0 + N z solves g x = h for every z, with N = Pi [-R11^-1 R12; I]: each reduced
// unknown is one free unknown plus the pivot unknowns it determines (not the orthonormal but
// dense basis an SVD gives, which would spread every reduced unknown over every block).
Elimination pivoted_null_space(const Eigen::MatrixXd& g, const Eigen::VectorXd& h, double tol) {
  const int k = static_cast<int>(g.cols());
  if (g.rows() == 0 || k == 0) return {Eigen::VectorXd::Zero(k), Eigen::MatrixXd::Identity(k, k)};
  const auto qr = pivoted_qr(g, tol);
  const int rank = static_cast<int>(qr.rank());
  // (Blocks of a matrix without entries are left alone throughout: Eigen offsets their null
  // data pointer.)
  if (rank == k) return {qr.solve(h), Eigen::MatrixXd(k, 0)};
  const auto r11 = qr.matrixR().topLeftCorner(rank, rank).triangularView<Eigen::Upper>();
  Eigen::MatrixXd n(k, k - rank);
  n.topRows(rank) = -r11.solve(qr.matrixR().topRightCorner(rank, k - rank));
  n.bottomRows(k - rank).setIdentity();
  return {qr.solve(h), qr.colsPermutation() * n};
}

void finish_elimination(const Eigen::MatrixXd& g, const Eigen::VectorXd& h, StandardForm& sf) {
  // Householder round-off (1e-17 where an entry is structurally 0) would otherwise mix
  // unknowns that the equalities do not couple.
  const double zero = kRelativeZero * (1.0 + max_abs(sf.N));
  sf.N = (sf.N.array().abs() <= zero).select(0.0, sf.N);
  sf.equality_residual = (g * sf.x0 - h).norm() / (1.0 + h.norm());
  sf.equalities_consistent = sf.equality_residual <= kEqualityTolerance;
}

// The equalities are eliminated in two stages: first through the unknowns that appear in no
// LMI block and not in the cost (Theorem 4.1's F, which only E^T P = F C involves), then, for
// what those cannot absorb, through the others. Each such pivot costs the LMI blocks
// nothing, so P, Y and the objective's unknowns stay themselves in the reduced problem and
// the blocks as sparse as they were written; CSDP's iterations cost less on sparse blocks.
void eliminate_equalities(const Problem& p, StandardForm& sf) {
  const int k = p.scalar_count();
  Eigen::MatrixXd g;
  Eigen::VectorXd h;
  stack_equalities(p, g, h);
  if (g.rows() == 0) {
    sf.x0 = Eigen::VectorXd::Zero(k);
    sf.N = Eigen::MatrixXd::Identity(k, k);
    return;
  }
  std::vector<char> in_lmi(static_cast<std::size_t>(k), 0);
  const auto mark = [&in_lmi](const AffineExpr& e) {
    for (int t = 0; t < e.term_count(); ++t) in_lmi[static_cast<std::size_t>(e.unknown(t))] = 1;
  };
  for (const auto& c : p.constraints()) mark(c.lhs);
  mark(p.cost());
  std::vector<int> only_eq, others;
  for (int j = 0; j < k; ++j) (in_lmi[static_cast<std::size_t>(j)] ? others : only_eq).push_back(j);
  const int ne = static_cast<int>(only_eq.size()), no = static_cast<int>(others.size());
  const double tol = 1e-10 * g.colwise().norm().maxCoeff();
  if (ne == 0 || no == 0) {  // nothing to prefer
    const Elimination all = pivoted_null_space(g, h, tol);
    sf.x0 = all.x0;
    sf.N = all.N;
    finish_elimination(g, h, sf);
    return;
  }

  // Stage 1: g_e x_e + g_o x_o = h, with Q^T g_e Pi = [R11 R12; 0 0].
  const auto qr = pivoted_qr(g(Eigen::all, only_eq), tol);
  const int r1 = static_cast<int>(qr.rank());
  const Eigen::MatrixXd qt_go = qr.householderQ().transpose() * g(Eigen::all, others);
  const Eigen::VectorXd qt_h = qr.householderQ().transpose() * h;
  const auto rows = static_cast<Eigen::Index>(g.rows()) - r1;
  // Stage 2: what the rows below R11 ask of x_o alone.
  const Elimination o = pivoted_null_space(qt_go.bottomRows(rows), qt_h.tail(rows), tol);

  // Reduced unknowns z = [free x_e; z_o]; R11 x_e,pivot = h1 - R12 x_e,free - T1 x_o.
  const int free_e = ne - r1, nz = free_e + static_cast<int>(o.N.cols());
  const auto r11 = qr.matrixR().topLeftCorner(r1, r1).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd t1 = qt_go.topRows(r1);
  Eigen::MatrixXd ne_n = Eigen::MatrixXd::Zero(ne, nz);  // x_e (pivoted order) = ... + n z
  Eigen::VectorXd ne_x0 = Eigen::VectorXd::Zero(ne);
  if (free_e > 0) {
    ne_n.topLeftCorner(r1, free_e) = -r11.solve(qr.matrixR().topRightCorner(r1, free_e));
    ne_n.bottomLeftCorner(free_e, free_e).setIdentity();
  }
  if (o.N.cols() > 0) ne_n.topRightCorner(r1, o.N.cols()) = -r11.solve(t1 * o.N);
  ne_x0.head(r1) = r11.solve(qt_h.head(r1) - t1 * o.x0);
  const Eigen::MatrixXd e_n = qr.colsPermutation() * ne_n;
  const Eigen::VectorXd e_x0 = qr.colsPermutation() * ne_x0;

  Eigen::MatrixXd n = Eigen::MatrixXd::Zero(k, nz);
  sf.x0 = Eigen::VectorXd::Zero(k);
  for (int i = 0; i < ne; ++i) {
    n.row(only_eq[static_cast<std::size_t>(i)]) = e_n.row(i);
    sf.x0(only_eq[static_cast<std::size_t>(i)]) = e_x0(i);
  }
  for (int i = 0; i < no; ++i) {
    if (o.N.cols() > 0) n.row(others[static_cast<std::size_t>(i)]).tail(o.N.cols()) = o.N.row(i);
    sf.x0(others[static_cast<std::size_t>(i)]) = o.x0(i);
  }
  sf.N = n;
  finish_elimination(g, h, sf);
}

LmiBlock reduce_constraint(const Constraint& c, const StandardForm& sf, double margin, int k) {
  LmiBlock b;
  b.name = c.name;
  b.size = c.lhs.rows();
  const double s = c.sign;
  Eigen::MatrixXd full = Eigen::MatrixXd::Zero(b.size * b.size, k);
  for (int t = 0; t < c.lhs.term_count(); ++t)
    full.col(c.lhs.unknown(t)) = s * vec(c.lhs.coefficient(t));
  const Eigen::MatrixXd shift =
      (c.strict ? margin : 0.0) * Eigen::MatrixXd::Identity(b.size, b.size);
  b.constant = vec(s * c.lhs.constant() - shift) + full * sf.x0;
  b.coefficients = full * sf.N;
  const double zero = kRelativeZero * (1.0 + max_abs(b.coefficients));
  b.coefficients = (b.coefficients.array().abs() <= zero).select(0.0, b.coefficients);
  return b;
}

// Drops the reduced unknowns no block depends on; if one of them has a cost, the problem is
// unbounded.
void drop_unused(StandardForm& sf) {
  const int n = static_cast<int>(sf.N.cols());
  std::vector<int> keep;
  const double zero = kRelativeZero * (1.0 + max_abs(sf.cost));
  for (int i = 0; i < n; ++i) {
    bool used = false;
    for (const auto& b : sf.blocks) used = used || max_abs(b.coefficients.col(i)) > 0.0;
    if (used)
      keep.push_back(i);
    else if (std::abs(sf.cost(i)) > zero)
      sf.unbounded = true;
  }
  if (static_cast<int>(keep.size()) == n) return;
  auto select = [&](const Eigen::MatrixXd& m) {
    Eigen::MatrixXd out(m.rows(), static_cast<Eigen::Index>(keep.size()));
    for (std::size_t j = 0; j < keep.size(); ++j)
      out.col(static_cast<Eigen::Index>(j)) = m.col(keep[j]);
    return out;
  };
  sf.N = select(sf.N);
  for (auto& b : sf.blocks) b.coefficients = select(b.coefficients);
  Eigen::VectorXd cost(static_cast<Eigen::Index>(keep.size()));
  for (std::size_t j = 0; j < keep.size(); ++j)
    cost(static_cast<Eigen::Index>(j)) = sf.cost(keep[j]);
  sf.cost = cost;
}

}  // namespace

StandardForm to_standard_form(const Problem& problem, double strict_margin) {
  const int k = problem.scalar_count();
  StandardForm sf;
  eliminate_equalities(problem, sf);
  for (const auto& c : problem.constraints())
    sf.blocks.push_back(reduce_constraint(c, sf, strict_margin, k));
  Eigen::VectorXd cost = Eigen::VectorXd::Zero(k);
  const AffineExpr& objective = problem.cost();
  for (int t = 0; t < objective.term_count(); ++t)
    cost(objective.unknown(t)) = objective.coefficient(t)(0, 0);
  sf.cost = sf.N.transpose() * cost;
  drop_unused(sf);
  return sf;
}

}  // namespace rotorforge::lmi
