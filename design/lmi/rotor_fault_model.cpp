#include "design/lmi/rotor_fault_model.hpp"

#include "design/lmi/builtin_models.hpp"

namespace rotorforge::observer {

ObserverProblem rotor_fault_problem(const VehicleParams<double>& vehicle, double gamma, double sigma) {
  const ModelCoefficients<double> m = ModelCoefficients<double>::from(vehicle);
  ObserverProblem p;
  p.model = "rotors";
  p.A = Eigen::MatrixXd::Zero(kRotorFaultStates, kRotorFaultStates);
  p.B = Eigen::MatrixXd::Zero(kRotorFaultStates, kRotorFaultChannels);
  const double drag[kRotorFaultChannels] = {m.a[3], m.a[6], m.a[8], m.a[11]};
  for (int c = 0; c < kRotorFaultChannels; ++c) {
    p.A(2 * c, 2 * c + 1) = 1.0;
    p.A(2 * c + 1, 2 * c + 1) = -drag[c];
    p.B(2 * c + 1, c) = 1.0;
  }
  p.C = Eigen::MatrixXd::Identity(kRotorFaultStates, kRotorFaultStates);
  p.E = p.B;
  p.Gamma = gamma * Eigen::MatrixXd::Identity(kRotorFaultChannels, kRotorFaultChannels);
  p.sigma = sigma;
  p.law = Law::fast;
  p.objective = default_objective();
  return p;
}

}  // namespace rotorforge::observer
