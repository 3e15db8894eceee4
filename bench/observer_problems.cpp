#include "bench/observer_problems.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

#include "design/lmi/builtin_models.hpp"
#include "runtime/vehicle.hpp"

namespace rotorforge::bench {

observer::ObserverProblem lmi51_only(observer::ObserverProblem p) {
  p.objective = observer::Objective{};
  p.objective.kind = observer::ObjectiveKind::feasibility;
  p.objective.decay_rate = 0.0;
  return p;
}

observer::ObserverProblem lmi51_min_gain(observer::ObserverProblem p) {
  p = lmi51_only(std::move(p));
  p.objective.kind = observer::ObjectiveKind::min_gain;
  p.objective.decay_rate = observer::kDefaultDecayRate;
  return p;
}

observer::ObserverProblem takeoff_observer() { return observer::takeoff_problem(); }

observer::ObserverProblem hover_observer() {
  const ModelCoefficients<double> m = ModelCoefficients<double>::from(paper_vehicle<double>());
  const double g = m.gravity;
  observer::ObserverProblem p;
  p.model = "hover12";
  // (9) at hover: angles and rates zero, U4 = g, varpi = 0 (ERRATA item 1 at equal speeds).
  // The products of rates and the gyroscopic terms vanish to first order; the translational
  // rows keep d(R_t e3 U4) = g [theta, -phi, 0] + e3 dU4 (ERRATA items 4-5).
  p.A = Eigen::MatrixXd::Zero(12, 12);
  for (int i = 0; i < 6; ++i) p.A(2 * i, 2 * i + 1) = 1.0;
  p.A(1, 1) = -m.a[3];
  p.A(3, 3) = -m.a[6];
  p.A(5, 5) = -m.a[8];
  p.A(7, 7) = -m.a[9];
  p.A(7, 2) = g;
  p.A(9, 9) = -m.a[10];
  p.A(9, 0) = -g;
  p.A(11, 11) = -m.a[11];
  p.B = Eigen::MatrixXd::Zero(12, 4);
  p.B(1, 0) = 1.0;   // U1 -> d(dphi)/dt
  p.B(3, 1) = 1.0;   // U2 -> d(dtheta)/dt
  p.B(5, 2) = 1.0;   // U3 -> d(dpsi)/dt
  p.B(11, 3) = 1.0;  // U4 -> d(dz)/dt
  p.C = Eigen::MatrixXd::Identity(12, 12);
  p.E = p.B;
  p.Gamma = observer::kDefaultGamma * Eigen::MatrixXd::Identity(4, 4);
  p.sigma = observer::kDefaultSigma;
  p.law = observer::Law::adaptive;
  p.objective = observer::default_objective();
  return p;
}

observer::ObserverProblem random_observer(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto draw = [&](int rows, int cols, double scale) {
    Eigen::MatrixXd m(rows, cols);
    for (int j = 0; j < cols; ++j)
      for (int i = 0; i < rows; ++i) m(i, j) = scale * normal(rng);
    return m;
  };
  const int p_out = std::max(2, n / 2);
  observer::ObserverProblem p;
  p.model = "random-" + std::to_string(n);
  // Scaled so that the spectrum stays O(1) for every n (some eigenvalues unstable).
  p.A = draw(n, n, 1.0 / std::sqrt(static_cast<double>(n)));
  p.C = draw(p_out, n, 1.0);
  p.E = draw(n, 1, 1.0);
  p.B = p.E;
  p.Gamma = observer::kDefaultGamma * Eigen::MatrixXd::Identity(1, 1);
  p.sigma = observer::kDefaultSigma;
  p.law = observer::Law::adaptive;
  return lmi51_min_gain(p);
}

const std::vector<int>& random_series_sizes() {
  static const std::vector<int> sizes = {2, 4, 8, 12, 16, 24};
  return sizes;
}

std::uint64_t random_series_seed(int n) { return 20160800u + static_cast<std::uint64_t>(n); }

}  // namespace rotorforge::bench
