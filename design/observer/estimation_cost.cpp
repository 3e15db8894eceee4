#include "design/observer/estimation_cost.hpp"

#include <cmath>
#include <limits>

#include "design/sim/metrics.hpp"
#include "design/sim/noise.hpp"
#include "runtime/fault_observer.hpp"

namespace rotorforge::observer {

namespace {

constexpr int kN = 2, kM = 1, kP = 2, kR = 1;

template <int Rows, int Cols>
void row_major(const Eigen::MatrixXd& m, double (&out)[Rows * Cols]) {
  for (int i = 0; i < Rows; ++i)
    for (int j = 0; j < Cols; ++j) out[i * Cols + j] = m(i, j);
}

}  // namespace

bool takeoff_sized(const ObserverProblem& p) {
  return p.A.rows() == kN && p.A.cols() == kN && p.B.cols() == kM && p.C.rows() == kP && p.E.cols() == kR;
}

double estimation_rms(const ObserverProblem& p, const Eigen::MatrixXd& L, const Eigen::MatrixXd& gamma_f,
                      const FaultSignal& fault, const EstimationRun& run) {
  return estimation_result(p, L, gamma_f, fault, run).rms;
}

EstimationResult estimation_result(const ObserverProblem& p, const Eigen::MatrixXd& L, const Eigen::MatrixXd& gamma_f,
                                   const FaultSignal& fault, const EstimationRun& run) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EstimationResult refused{nan, nan, std::vector<double>(fault.base.step_times().size(), nan)};
  if (!takeoff_sized(p) || !(p.sample_period > 0.0)) return refused;
  double a[kN * kN], b[kN * kM], c[kP * kN], e[kN * kR], l[kN * kP], gf[kR * kP];
  row_major<kN, kN>(p.A, a);
  row_major<kN, kM>(p.B, b);
  row_major<kP, kN>(p.C, c);
  row_major<kN, kR>(p.E, e);
  row_major<kN, kP>(L, l);
  row_major<kR, kP>(gamma_f, gf);
  FaultObserver<double, kN, kM, kP, kR> obs;
  if (!obs.configure(a, b, c, e, l, gf, p.sigma, p.sample_period,
                     p.law == Law::fast ? FaultLaw::kFast : FaultLaw::kAdaptive))
    return refused;
  // The scenario metrics' accumulator (its window and position figures are unused here).
  sim::MetricsAccumulator metrics({0.0, run.duration}, fault.base.step_times());

  sim::BandLimitedNoise noise(sim::unit_band_limited(p.noise_sample_time, kP, run.seed));
  const Eigen::Matrix2d A = p.A;
  const Eigen::Vector2d E = p.E.col(0);
  // dx/dt = A x + E f(t) (u = 0), RK4 over each sample period: the plant's ZOH-free fault is
  // integrated, as the simulator's plant integrates it.
  auto rhs = [&](const Eigen::Vector2d& x, double t) -> Eigen::Vector2d { return A * x + E * fault.value(t); };
  const double h = p.sample_period;
  const long steps = std::lround(run.duration / h);
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  const double u[kM] = {0.0};
  double sum = 0.0;
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * h;
    double n[6] = {0, 0, 0, 0, 0, 0};
    if (run.noisy) noise.sample(t, n);
    const Eigen::Vector2d yx = p.C * x;
    double y[kP];
    for (int i = 0; i < kP; ++i)
      y[i] = yx(i) + (run.noisy && i < p.measurement_noise.size() ? p.measurement_noise(i) * n[i] : 0.0);
    obs.update(y, u);
    const double f = fault.value(t), f_hat = obs.fault_estimate()[0];
    const double err = f_hat - f;
    sum += err * err;
    metrics.on_fault_sample(t, f, f_hat);
    const Eigen::Vector2d k1 = rhs(x, t), k2 = rhs(x + 0.5 * h * k1, t + 0.5 * h),
                          k3 = rhs(x + 0.5 * h * k2, t + 0.5 * h), k4 = rhs(x + h * k3, t + h);
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  sim::Metrics m;
  metrics.finish(m, model::State{}, Reference<double>{});
  return {std::sqrt(sum / static_cast<double>(steps + 1)), m.fault_rms_error, m.fault_settling_times};
}

}  // namespace rotorforge::observer
