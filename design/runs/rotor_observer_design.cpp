#include "design/runs/rotor_observer_design.hpp"

#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "design/common/errors.hpp"
#include "design/lmi/design_observer.hpp"
#include "design/lmi/rotor_fault_model.hpp"

namespace rotorforge::runs {

namespace {

RotorObserverDesign design(const VehicleParams<double>& vehicle, double sample_period) {
  observer::ObserverProblem p =
      observer::rotor_fault_problem(vehicle, kRotorObserverGamma, kRotorObserverSigma);
  p.sample_period = sample_period;
  // design_observer throws NoSolution unless the certificate (continuous and discrete) passes.
  const observer::ObserverDesign d = observer::design_observer(p);
  const Eigen::MatrixXd gf = d.gamma_f();
  RotorObserverDesign out;
  constexpr int n = observer::kRotorFaultStates, r = observer::kRotorFaultChannels;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      out.gains.A[i * n + j] = p.A(i, j);
      out.gains.C[i * n + j] = p.C(i, j);
      out.gains.L[i * n + j] = d.L(i, j);
    }
    for (int j = 0; j < r; ++j) {
      out.gains.B[i * r + j] = p.B(i, j);
      out.gains.E[i * r + j] = p.E(i, j);
    }
  }
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < n; ++j) out.gains.gamma_f[i * n + j] = gf(i, j);
  out.gains.sigma = p.sigma;
  out.gains.law = FaultLaw::kFast;
  out.decay_rate = d.objective_value;
  out.spectral_radius = d.certificate.discrete_spectral_radius;
  out.solve_seconds = d.solve_seconds;
  return out;
}

// The parameters the design depends on: the coefficients a_i of (9) and the period.
std::vector<double> key_of(const VehicleParams<double>& v, double sample_period) {
  const ModelCoefficients<double> m = ModelCoefficients<double>::from(v);
  return {m.a[3], m.a[6], m.a[8], m.a[11], sample_period};
}

}  // namespace

const RotorObserverDesign& rotor_observer_for(const VehicleParams<double>& vehicle, double sample_period) {
  static std::mutex mutex;
  static std::map<std::vector<double>, std::unique_ptr<RotorObserverDesign>> designs;
  const std::lock_guard<std::mutex> lock(mutex);
  std::unique_ptr<RotorObserverDesign>& slot = designs[key_of(vehicle, sample_period)];
  if (!slot) slot = std::make_unique<RotorObserverDesign>(design(vehicle, sample_period));
  return *slot;
}

}  // namespace rotorforge::runs
