#include "design/lmi/standard_form.hpp"

#include <Eigen/SVD>

namespace rotorforge::lmi {

namespace {

// Round-off left by the null-space product (1e-17 where a coefficient is structurally 0)
// would otherwise make every unknown appear in every block.
constexpr double kRelativeZero = 1e-13;
// An equality system whose least-squares residual exceeds this has no solution.
constexpr double kEqualityTolerance = 1e-9;

double max_abs(const Eigen::MatrixXd& m) { return m.size() == 0 ? 0.0 : m.cwiseAbs().maxCoeff(); }

Eigen::VectorXd vec(const Eigen::MatrixXd& m) {
  return Eigen::Map<const Eigen::VectorXd>(m.data(), m.size());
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
        for (const auto& [x, m] : e.lhs.terms()) g(r, x) = m(i, j);
      }
    }
  }
}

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
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(g, Eigen::ComputeThinU | Eigen::ComputeFullV);
  svd.setThreshold(1e-10);
  const int rank = static_cast<int>(svd.rank());
  sf.x0 = svd.solve(h);
  sf.N = svd.matrixV().rightCols(k - rank);
  sf.equality_residual = (g * sf.x0 - h).norm() / (1.0 + h.norm());
  sf.equalities_consistent = sf.equality_residual <= kEqualityTolerance;
}

LmiBlock reduce_constraint(const Constraint& c, const StandardForm& sf, double margin, int k) {
  LmiBlock b;
  b.name = c.name;
  b.size = c.lhs.rows();
  const double s = c.sign;
  Eigen::MatrixXd full = Eigen::MatrixXd::Zero(b.size * b.size, k);
  for (const auto& [x, m] : c.lhs.terms()) full.col(x) = s * vec(m);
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
  for (const auto& [x, m] : problem.cost().terms()) cost(x) = m(0, 0);
  sf.cost = sf.N.transpose() * cost;
  drop_unused(sf);
  return sf;
}

}  // namespace rotorforge::lmi
