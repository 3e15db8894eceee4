// Test-only simulation of the linear take-off model (58)-(60) with a fault, and of a runtime
// FaultObserver watching it. The plant is discretised exactly (zero-order hold on u + f,
// through Eigen's matrix exponential), independently of the observer's RK4 step.
#ifndef ROTORFORGE_TESTS_OBSERVER_TAKEOFF_SIMULATION_HPP
#define ROTORFORGE_TESTS_OBSERVER_TAKEOFF_SIMULATION_HPP

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <type_traits>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "design/lmi/design_observer.hpp"
#include "runtime/fault_observer.hpp"

namespace rotorforge::testing {

using TakeoffObserver = FaultObserver<double, 2, 1, 2, 1>;

struct FaultRun {
  std::vector<double> t, f, f_hat;
  // RMS of f_hat - f over t >= t0.
  double rms_error_after(double t0) const {
    double s = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= t0) {
        s += (f_hat[i] - f[i]) * (f_hat[i] - f[i]);
        ++n;
      }
    return std::sqrt(s / n);
  }
  // |f_hat - f| at the last sample before time t1.
  double error_before(double t1) const {
    std::size_t k = 0;
    while (k + 1 < t.size() && t[k + 1] < t1) ++k;
    return std::abs(f_hat[k] - f[k]);
  }
};

// The fault schedule of Fig. 9 (ERRATA: 1 on [0, 7), 1.5 on [7, 20], 0.5 after 20 s).
inline double step_fault(double t) { return t < 7.0 ? 1.0 : (t <= 20.0 ? 1.5 : 0.5); }
inline double sine_fault(double t) { return 1.5 * std::sin(t); }  // Fig. 10

// Configures a runtime observer from a design (row-major copies of its matrices).
template <class Obs, class T = double>
bool configure_from(Obs& obs, const observer::ObserverDesign& d, double dt) {
  auto rm = [](const Eigen::MatrixXd& m) {
    std::vector<T> v;
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      for (Eigen::Index j = 0; j < m.cols(); ++j) v.push_back(static_cast<T>(m(i, j)));
    return v;
  };
  const auto a = rm(d.problem.A), b = rm(d.problem.B), c = rm(d.problem.C), e = rm(d.problem.E),
             l = rm(d.L), gf = rm(d.gamma_f());
  const FaultLaw law = d.problem.law == observer::Law::fast ? FaultLaw::kFast : FaultLaw::kAdaptive;
  return obs.configure(a.data(), b.data(), c.data(), e.data(), l.data(), gf.data(),
                       static_cast<T>(d.problem.sigma), static_cast<T>(dt), law);
}

// Runs plant and observer for `duration` seconds at sample period dt with a climb input
// u = 0.5 m/s^2 (U4 - g of (58)) and fault f(t) entering like u (B = E = [0; 1]).
template <class Obs>
FaultRun run_takeoff(Obs& obs, const Eigen::MatrixXd& a, const std::function<double(double)>& fault,
                     double duration, double dt) {
  using Scalar = typename std::remove_const<
      typename std::remove_pointer<decltype(obs.fault_estimate())>::type>::type;
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(3, 3);  // exact ZOH: exp([[A, B], [0, 0]] dt)
  aug.topLeftCorner(2, 2) = a;
  aug(1, 2) = 1.0;
  const Eigen::MatrixXd phi = (aug * dt).exp();
  const Eigen::Matrix2d ad = phi.topLeftCorner(2, 2);
  const Eigen::Vector2d bd = phi.topRightCorner(2, 1);
  Eigen::Vector2d x(0.0, 0.0);
  const double u = 0.5;
  FaultRun run;
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    const double f = fault(t);
    const Scalar y[2] = {static_cast<Scalar>(x(0)), static_cast<Scalar>(x(1))};
    const Scalar us[1] = {static_cast<Scalar>(u)};
    obs.update(y, us);
    run.t.push_back(t);
    run.f.push_back(f);
    run.f_hat.push_back(static_cast<double>(obs.fault_estimate()[0]));
    x = ad * x + bd * (u + f);
  }
  return run;
}

}  // namespace rotorforge::testing

#endif  // ROTORFORGE_TESTS_OBSERVER_TAKEOFF_SIMULATION_HPP
