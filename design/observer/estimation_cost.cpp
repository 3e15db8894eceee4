#include "design/observer/estimation_cost.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "design/sim/metrics.hpp"
#include "design/sim/noise.hpp"
#include "runtime/fault_observer.hpp"

namespace rotorforge::observer {

namespace {

template <int Rows, int Cols>
void row_major(const Eigen::MatrixXd& m, double (&out)[Rows * Cols]) {
  for (int i = 0; i < Rows; ++i)
    for (int j = 0; j < Cols; ++j) out[i * Cols + j] = m(i, j);
}

bool sized(const ObserverProblem& p, int n, int m, int outputs, int r) {
  return p.A.rows() == n && p.A.cols() == n && p.B.cols() == m && p.C.rows() == outputs && p.E.cols() == r;
}

// The band-limited generator at unit variance on `outputs` channels, six to a generator (its
// width): the first six are exactly the single generator's of the take-off observer, the
// next ones come from generators with seeds of their own.
class MeasurementNoise {
 public:
  MeasurementNoise(double sample_time, int outputs, std::uint64_t seed) {
    for (int first = 0, bank = 0; first < outputs; first += 6, ++bank)
      banks_.emplace_back(sim::unit_band_limited(sample_time, std::min(6, outputs - first),
                                                 seed ^ (0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(bank))));
  }
  // n[i] for i < outputs; n must hold 6 entries per generator.
  void sample(double t, double* n) {
    for (std::size_t b = 0; b < banks_.size(); ++b) {
      double six[6];
      banks_[b].sample(t, six);
      for (int i = 0; i < 6; ++i) n[6 * b + static_cast<std::size_t>(i)] = six[i];
    }
  }

 private:
  std::vector<sim::BandLimitedNoise> banks_;
};

// One run of the runtime observer FaultObserver<N, M, P, R> on the model's outputs.
template <int N, int M, int P, int R>
EstimationResult run_observer(const ObserverProblem& p, const Eigen::MatrixXd& L, const Eigen::MatrixXd& gamma_f,
                              const FaultSignal& fault, const EstimationRun& run, const EstimationResult& refused) {
  double a[N * N], b[N * M], c[P * N], e[N * R], l[N * P], gf[R * P];
  row_major<N, N>(p.A, a);
  row_major<N, M>(p.B, b);
  row_major<P, N>(p.C, c);
  row_major<N, R>(p.E, e);
  row_major<N, P>(L, l);
  row_major<R, P>(gamma_f, gf);
  FaultObserver<double, N, M, P, R> obs;
  if (!obs.configure(a, b, c, e, l, gf, p.sigma, p.sample_period,
                     p.law == Law::fast ? FaultLaw::kFast : FaultLaw::kAdaptive))
    return refused;
  // The scenario metrics' accumulator (its window and position figures are unused here).
  sim::MetricsAccumulator metrics({0.0, run.duration}, fault.base.step_times());

  MeasurementNoise noise(p.noise_sample_time, P, run.seed);
  const Eigen::Matrix<double, N, N> A = p.A;
  const Eigen::Matrix<double, N, 1> E = p.E.col(run.channel);
  const Eigen::Matrix<double, P, N> C = p.C;
  using State = Eigen::Matrix<double, N, 1>;
  // dx/dt = A x + E f (u = 0), RK4 over each sample period with the fault held at its value
  // at the period's start, as the simulator's plant holds it (model::PlantInput::thrust_fault
  // is set once per step): the estimate then follows the fault the scenarios fly, which lags
  // f(t) by half a step on average (at 1 ms, 1.1e-3 RMS error on 1.5 sin t by itself).
  double f_held = 0.0;
  auto rhs = [&](const State& x, double) -> State { return A * x + E * f_held; };
  const double h = p.sample_period;
  const long steps = std::lround(run.duration / h);
  State x = State::Zero();
  const double u[M] = {};
  double sum = 0.0;
  std::vector<double> errors;
  if (run.keep_errors) errors.reserve(static_cast<std::size_t>(steps + 1));
  constexpr int kNoiseWidth = 6 * ((P + 5) / 6);
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * h;
    double n[kNoiseWidth] = {};
    if (run.noisy) noise.sample(t, n);
    const Eigen::Matrix<double, P, 1> yx = C * x;
    double y[P];
    for (int i = 0; i < P; ++i)
      y[i] = yx(i) + (run.noisy && i < p.measurement_noise.size() ? p.measurement_noise(i) * n[i] : 0.0);
    obs.update(y, u);
    const double f = fault.value(t), f_hat = obs.fault_estimate()[run.channel];
    const double err = f_hat - f;
    sum += err * err;
    if (run.keep_errors) errors.push_back(err);
    metrics.on_fault_sample(t, f, f_hat);
    f_held = f;
    const State k1 = rhs(x, t), k2 = rhs(x + 0.5 * h * k1, t + 0.5 * h), k3 = rhs(x + 0.5 * h * k2, t + 0.5 * h),
                k4 = rhs(x + h * k3, t + h);
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  sim::Metrics m;
  metrics.finish(m, model::State{}, Reference<double>{});
  return {std::sqrt(sum / static_cast<double>(steps + 1)), m.fault_rms_error, m.fault_settling_times,
          std::move(errors)};
}

}  // namespace

bool takeoff_sized(const ObserverProblem& p) { return sized(p, 2, 1, 2, 1); }

bool rotor_sized(const ObserverProblem& p) { return sized(p, 8, 4, 8, 4); }

double estimation_rms(const ObserverProblem& p, const Eigen::MatrixXd& L, const Eigen::MatrixXd& gamma_f,
                      const FaultSignal& fault, const EstimationRun& run) {
  return estimation_result(p, L, gamma_f, fault, run).rms;
}

EstimationResult estimation_result(const ObserverProblem& p, const Eigen::MatrixXd& L, const Eigen::MatrixXd& gamma_f,
                                   const FaultSignal& fault, const EstimationRun& run) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const EstimationResult refused{nan, nan, std::vector<double>(fault.base.step_times().size(), nan), {}};
  if (!(p.sample_period > 0.0) || run.channel < 0 || run.channel >= p.E.cols()) return refused;
  if (takeoff_sized(p)) return run_observer<2, 1, 2, 1>(p, L, gamma_f, fault, run, refused);
  if (rotor_sized(p)) return run_observer<8, 4, 8, 4>(p, L, gamma_f, fault, run, refused);
  return refused;
}

}  // namespace rotorforge::observer
