// The LMI layer: expressions, reduction to standard form, the CSDP backend and its statuses.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "design/lmi/affine_expr.hpp"
#include "design/lmi/problem.hpp"
#include "design/lmi/solve.hpp"
#include "design/lmi/standard_form.hpp"

namespace rotorforge::lmi {
namespace {

Eigen::MatrixXd one(double v) { return Eigen::MatrixXd::Constant(1, 1, v); }

TEST(AffineExpr, EvaluatesProductsTransposesHeAndBlocksLikeEigen) {
  Problem p;
  const MatrixVar X = p.symmetric(3, "X");
  const MatrixVar Y = p.full(3, 2, "Y");
  const Eigen::MatrixXd A = Eigen::MatrixXd::Random(3, 3), B = Eigen::MatrixXd::Random(2, 3);
  const AffineExpr e = lmi::block({{He(A * AffineExpr(X)), AffineExpr(Y) * B * 2.0 + AffineExpr(A)},
                                   {AffineExpr(Y).transpose(), AffineExpr::zeros(2, 3)}});
  const Eigen::VectorXd x = Eigen::VectorXd::Random(p.scalar_count());
  Eigen::MatrixXd xv = Eigen::MatrixXd::Zero(3, 3), yv(3, 2);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) xv(i, j) = x(X.index(i, j));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) yv(i, j) = x(Y.index(i, j));
  Eigen::MatrixXd expected(5, 6);
  expected << A * xv + (A * xv).transpose(), yv * B * 2.0 + A, yv.transpose(),
      Eigen::MatrixXd::Zero(2, 3);
  EXPECT_LT((e.value(x) - expected).norm(), 1e-12);
  EXPECT_EQ(p.scalar_count(), 6 + 6);  // symmetric 3x3 has 6 unknowns
  EXPECT_EQ(X.index(0, 2), X.index(2, 0));
}

TEST(AffineExpr, TraceAndScaledScalar) {
  Problem p;
  const MatrixVar X = p.symmetric(2, "X");
  const MatrixVar t = p.scalar("t");
  Eigen::VectorXd x(4);
  x << 1.0, 2.0, 3.0, -0.5;  // X = [[1, 2], [2, 3]], t = -0.5
  EXPECT_DOUBLE_EQ(trace(AffineExpr(X)).value(x)(0, 0), 4.0);
  const Eigen::MatrixXd t_times_identity =
      scaled(AffineExpr(t), Eigen::Matrix2d::Identity()).value(x);
  EXPECT_EQ(t_times_identity, Eigen::MatrixXd(-0.5 * Eigen::Matrix2d::Identity()));
}

TEST(AffineExpr, RejectsMisuse) {
  Problem p;
  const MatrixVar Y = p.full(2, 3, "Y");
  EXPECT_THROW(AffineExpr(Y) + AffineExpr::zeros(3, 2), std::invalid_argument);
  EXPECT_THROW(p.add(AffineExpr(Y) < 0.0, "not square"), std::invalid_argument);
  const MatrixVar Z = p.full(2, 2, "Z");
  EXPECT_THROW(p.add(AffineExpr(Z) < 0.0, "not symmetric"), std::invalid_argument);
  EXPECT_THROW((void)(AffineExpr(Z) < 1.0), std::invalid_argument);
}

TEST(Solve, SmallestTWithAPositiveSemidefiniteMatrix) {
  // min t s.t. [[t, 1], [1, t]] >= 0: t = 1.
  Problem p;
  const MatrixVar t = p.scalar("t");
  Eigen::Matrix2d j;
  j << 0.0, 1.0, 1.0, 0.0;
  p.add(scaled(AffineExpr(t), Eigen::Matrix2d::Identity()) + AffineExpr(Eigen::MatrixXd(j)) >= 0.0,
        "psd");
  p.minimise(AffineExpr(t));
  const Solution s = solve(p);
  ASSERT_EQ(s.status, Status::success);
  EXPECT_NEAR(s.objective, 1.0, 1e-6);
}

// The largest eigenvalue of a fixed symmetric matrix as an SDP: min t s.t. t I - M >= 0.
Problem largest_eigenvalue_problem(const Eigen::Matrix3d& m) {
  Problem p;
  const MatrixVar t = p.scalar("t");
  p.add(scaled(AffineExpr(t), Eigen::Matrix3d::Identity()) - AffineExpr(Eigen::MatrixXd(m)) >= 0.0,
        "above_spectrum");
  p.minimise(AffineExpr(t));
  return p;
}

Eigen::Matrix3d test_matrix() {
  Eigen::Matrix3d m;
  m << 2.0, -1.0, 0.5, -1.0, 3.0, 0.25, 0.5, 0.25, -1.0;
  return m;
}

TEST(Solve, TheDefaultStepFractionsGiveCsdpsOwnAnswer) {
  const Problem p = largest_eigenvalue_problem(test_matrix());
  SolveOptions own;
  own.csdp = csdp_defaults();
  const Solution fast = solve(p), slow = solve(p, own);
  ASSERT_EQ(fast.status, Status::success);
  ASSERT_EQ(slow.status, Status::success);
  EXPECT_FALSE(fast.retried);
  const double lmax = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(test_matrix()).eigenvalues().maxCoeff();
  EXPECT_NEAR(fast.objective, lmax, 1e-7 * lmax);
  EXPECT_NEAR(fast.objective, slow.objective, 1e-7 * lmax);
  EXPECT_EQ(csdp_defaults().max_step_fraction, 0.97);  // CSDP's param.csdp default
  EXPECT_GT(CsdpSettings{}.max_step_fraction, csdp_defaults().max_step_fraction);
}

TEST(Solve, NumericalTroubleIsSolvedAgainWithCsdpsOwnParameters) {
  const Problem p = largest_eigenvalue_problem(test_matrix());
  SolveOptions o;
  o.csdp.max_iterations = 1;  // stops with "maximum iterations reached"
  const Solution retried = solve(p, o);
  EXPECT_TRUE(retried.retried);
  ASSERT_EQ(retried.status, Status::success);
  o.retry_on_trouble = false;
  const Solution alone = solve(p, o);
  EXPECT_FALSE(alone.retried);
  EXPECT_EQ(alone.status, Status::max_iterations);
}

TEST(Solve, LargestEigenvalueAsAnSdp) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Random(4, 4);
  m = (m + m.transpose()).eval();
  Problem p;
  const MatrixVar t = p.scalar("t");
  p.add(scaled(AffineExpr(t), Eigen::MatrixXd::Identity(4, 4)) - AffineExpr(m) >= 0.0, "bound");
  p.minimise(AffineExpr(t));
  const Solution s = solve(p);
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s.objective,
              Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues().maxCoeff(), 1e-6);
}

TEST(Solve, EqualitiesAreEliminatedAndHold) {
  // min trace(X) s.t. X >= 0, X(0,1) = 1, X(0,0) = 2X(1,1): X = [[sqrt2, 1], [1, 1/sqrt2]].
  Problem p;
  const MatrixVar X = p.symmetric(2, "X");
  const Eigen::MatrixXd e0 = Eigen::Vector2d(1, 0), e1 = Eigen::Vector2d(0, 1);
  const AffineExpr x = AffineExpr(X);
  p.add(x >= 0.0, "psd");
  p.add(e0.transpose() * x * e1 == AffineExpr(one(1.0)), "offdiag");
  p.add(e0.transpose() * x * e0 == 2.0 * (e1.transpose() * x * e1), "ratio");
  p.minimise(trace(x));
  const Solution s = solve(p);
  ASSERT_TRUE(s.ok());
  const Eigen::MatrixXd v = s.value(X);
  EXPECT_NEAR(v(0, 1), 1.0, 1e-9);
  EXPECT_NEAR(v(0, 0), 2.0 * v(1, 1), 1e-9);
  EXPECT_NEAR(s.objective, std::sqrt(2.0) + 1.0 / std::sqrt(2.0), 1e-6);
}

TEST(StandardForm, EqualitiesAreEliminatedThroughTheUnknownsNoLmiContains) {
  // (51)'s E^T P = F C couples P and F only, and F is in no LMI: eliminating F leaves every
  // block as sparse as it was written (a dense null-space basis would spread every reduced
  // unknown over P, Y and F, and every solver iteration would pay for it).
  Problem p;
  const MatrixVar P = p.symmetric(2, "P");
  const MatrixVar Y = p.full(2, 2, "Y");
  const MatrixVar F = p.full(1, 2, "F");
  const Eigen::MatrixXd E = Eigen::Vector2d(0.3, 1.0), C = Eigen::Matrix2d::Identity();
  p.add(AffineExpr(P) >= AffineExpr::identity(2), "normalisation");
  p.add(E.transpose() * AffineExpr(P) == AffineExpr(F) * C, "equality");
  p.add(lmi::symmetric_block(AffineExpr::identity(2), AffineExpr(Y), AffineExpr::identity(2)) >=
            0.0,
        "y_only");
  const StandardForm sf = to_standard_form(p, 1e-6);
  ASSERT_EQ(sf.unknowns(), 3 + 4);  // F is fixed by P
  const auto entries = [](const LmiBlock& b) { return (b.coefficients.array() != 0.0).count(); };
  // P11, P22 one entry each, P12 two; each of Y's entries twice: as written. E's 0.3 makes
  // P12's column of the equality the longest, so a QR pivoting on norms alone would solve for
  // P12 and spread F over P >= I.
  EXPECT_EQ(entries(sf.blocks[0]), 4);
  EXPECT_EQ(entries(sf.blocks[1]), 8);
  const Eigen::VectorXd x = sf.x0 + sf.N * Eigen::VectorXd::LinSpaced(sf.unknowns(), 1.0, 2.0);
  const Eigen::MatrixXd pv = AffineExpr(P).value(x), fv = AffineExpr(F).value(x);
  EXPECT_LT((E.transpose() * pv - fv * C).norm(), 1e-12);
}

TEST(Solve, StrictConstraintsKeepTheirMargin) {
  Problem p;
  const MatrixVar x = p.scalar("x");
  p.add(AffineExpr(x) < 0.0, "negative");
  p.maximise(AffineExpr(x));
  SolveOptions o;
  o.strict_margin = 1e-3;
  const Solution s = solve(p, o);
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s.objective, -1e-3, 1e-7);
}

TEST(Solve, InfeasibleLmisAreReportedAsDualInfeasible) {
  Problem p;
  const MatrixVar x = p.scalar("x");
  p.add(AffineExpr(x) >= AffineExpr(one(1.0)), "above");
  p.add(AffineExpr(x) <= AffineExpr(one(-1.0)), "below");
  const Solution s = solve(p);
  EXPECT_EQ(s.status, Status::dual_infeasible);
  EXPECT_EQ(status_name(s.status), "dual infeasible");
  EXPECT_FALSE(s.ok());
  EXPECT_FALSE(s.retried);  // a verdict, not numerical trouble: not solved again
}

TEST(Solve, UnboundedObjectiveIsReportedAsPrimalInfeasible) {
  Problem p;
  const MatrixVar x = p.scalar("x");
  p.add(AffineExpr(x) <= AffineExpr(one(1.0)), "below");
  p.minimise(AffineExpr(x));
  EXPECT_EQ(solve(p).status, Status::primal_infeasible);
}

TEST(Solve, DecidedWithoutTheSolverWhenNothingIsLeftToChoose) {
  Problem p;
  const MatrixVar x = p.scalar("x");
  const MatrixVar y = p.scalar("y");
  p.add(AffineExpr(x) == AffineExpr(one(1.0)), "fix");
  p.add(AffineExpr(x) == AffineExpr(one(2.0)), "contradict");
  EXPECT_EQ(solve(p).status, Status::inconsistent_equalities);

  Problem q;
  const MatrixVar u = q.scalar("u");
  q.add(AffineExpr(u) == AffineExpr(one(-1.0)), "fix");
  q.add(AffineExpr(u) >= 0.0, "sign");
  EXPECT_EQ(solve(q).status, Status::dual_infeasible);

  Problem r;
  const MatrixVar v = r.scalar("v");
  r.add(AffineExpr(v) >= 0.0, "sign");
  r.minimise(AffineExpr(v) + AffineExpr(r.scalar("free")));
  EXPECT_EQ(solve(r).status, Status::unbounded_direction);
  (void)y;
}

TEST(Solve, PrintsNothing) {
  Problem p;
  const MatrixVar X = p.symmetric(3, "X");
  p.add(AffineExpr(X) >= AffineExpr::identity(3), "psd");
  p.minimise(trace(AffineExpr(X)));
  ::testing::internal::CaptureStdout();
  const Solution s = solve(p);
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_TRUE(s.ok());
}

TEST(SolverStatus, NamesEveryCsdpCode) {
  EXPECT_EQ(status_from_csdp(0), Status::success);
  EXPECT_EQ(status_from_csdp(1), Status::primal_infeasible);
  EXPECT_EQ(status_from_csdp(2), Status::dual_infeasible);
  EXPECT_EQ(status_from_csdp(3), Status::partial);
  EXPECT_EQ(status_from_csdp(4), Status::max_iterations);
  EXPECT_EQ(status_from_csdp(9), Status::not_finite);
  EXPECT_EQ(status_from_csdp(42), Status::other_failure);
  EXPECT_TRUE(has_solution(Status::partial));
  EXPECT_FALSE(has_solution(Status::max_iterations));
  EXPECT_EQ(status_name(Status::partial), "partial success");
  EXPECT_EQ(status_name(Status::stuck_primal), "stuck at edge of primal feasibility");
}

}  // namespace
}  // namespace rotorforge::lmi
