#include "design/runs/rotor_observer_design.hpp"

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "design/common/errors.hpp"
#include "design/lmi/design_observer.hpp"
#include "design/lmi/rotor_fault_model.hpp"

namespace rotorforge::runs {

namespace {

RotorObserverDesign design(const VehicleParams<double>& vehicle, double sample_period,
                           const sim::SensorNoiseSpec& noise) {
  const observer::ObserverProblem p = rotor_observer_problem(vehicle, sample_period, noise);
  // Every candidate certified (continuous and discrete); the chosen Gammas together certified
  // again, or NoSolution.
  RotorObserverDesign out;
  observer::SelectionOptions o;
  o.gammas = rotor_observer_gammas();
  out.selection = observer::select_channel_gammas(p, o);
  const observer::ObserverDesign& d = out.selection.design;
  const Eigen::MatrixXd gf = d.gamma_f();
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
  for (int i = 0; i < r; ++i) out.gamma[static_cast<std::size_t>(i)] = d.problem.Gamma(i, i);
  out.gains.sigma = p.sigma;
  out.gains.law = FaultLaw::kFast;
  out.decay_rate = d.objective_value;
  out.spectral_radius = d.certificate.discrete_spectral_radius;
  out.solve_seconds = d.solve_seconds;
  return out;
}

// The parameters the design depends on: the coefficients a_i of (9), the period and the noise.
std::vector<double> key_of(const VehicleParams<double>& v, double sample_period, const sim::SensorNoiseSpec& n) {
  const ModelCoefficients<double> m = ModelCoefficients<double>::from(v);
  return {m.a[3], m.a[6], m.a[8], m.a[11], sample_period, n.angle, n.rate, n.position, n.velocity};
}

}  // namespace

observer::ObserverProblem rotor_observer_problem(const VehicleParams<double>& vehicle, double sample_period,
                                                 const sim::SensorNoiseSpec& noise) {
  observer::ObserverProblem p = observer::rotor_fault_problem(vehicle, kRotorObserverGamma, kRotorObserverSigma);
  p.sample_period = sample_period;
  // y = [phi, dphi, theta, dtheta, psi, dpsi, z, dz]: what the controller measures
  // (sim::SensorNoise adds white Gaussian noise, one sample per control step, by kind of state).
  p.measurement_noise.resize(observer::kRotorFaultStates);
  for (int c = 0; c < 3; ++c) {
    p.measurement_noise(2 * c) = noise.angle;
    p.measurement_noise(2 * c + 1) = noise.rate;
  }
  p.measurement_noise(6) = noise.position;
  p.measurement_noise(7) = noise.velocity;
  // Held for one sample period at unit variance: white Gaussian noise per control step, the
  // statistics of sim::SensorNoise.
  p.noise_sample_time = sample_period;
  p.requirements.step_settling_time = kRotorObserverSettlingTime;
  p.requirements.sine_rms_error = kRotorObserverSineError;
  p.requirements.sine_frequency = 1.0;
  return p;
}

std::vector<double> rotor_observer_gammas() {
  std::vector<double> g;
  for (int k = 4; k <= 12; ++k) g.push_back(std::pow(10.0, k / 4.0));
  return g;
}

sim::SensorNoiseSpec rotor_measurement_noise(const spec::Spec& s) {
  sim::SensorNoiseSpec n;
  n.angle = s.verification.sensor_angle;
  n.rate = s.verification.sensor_rate;
  n.position = s.verification.sensor_position;
  n.velocity = s.verification.sensor_velocity;
  return n;
}

const RotorObserverDesign& rotor_observer_for(const VehicleParams<double>& vehicle, double sample_period,
                                              const sim::SensorNoiseSpec& noise) {
  static std::mutex mutex;
  static std::map<std::vector<double>, std::unique_ptr<RotorObserverDesign>> designs;
  const std::lock_guard<std::mutex> lock(mutex);
  std::unique_ptr<RotorObserverDesign>& slot = designs[key_of(vehicle, sample_period, noise)];
  if (!slot) slot = std::make_unique<RotorObserverDesign>(design(vehicle, sample_period, noise));
  return *slot;
}

const RotorObserverDesign& rotor_observer_for(const spec::Spec& s, double sample_period) {
  return rotor_observer_for(s.vehicle, sample_period, rotor_measurement_noise(s));
}

}  // namespace rotorforge::runs
