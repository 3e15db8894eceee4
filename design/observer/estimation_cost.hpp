// How well one observer design estimates one fault: the runtime observer
// (runtime/fault_observer.hpp, exact discretisation at the controller's sample period) reads
// the outputs y = C x of the observer's own linear model (44) driven by the fault, with or
// without the measurement noise of observer.measurement_noise, and the RMS of f^ - f is
// taken over every sample of the run.
//
// The model's input is held at u = 0: (44) and (46) share A, B and the observer's error
// dynamics (48) with (49) do not contain u, so on the take-off model the estimation error of
// a flight is the one of this run.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "design/lmi/observer_problem.hpp"
#include "design/observer/fault_signals.hpp"

namespace rotorforge::observer {

struct EstimationRun {
  double duration = 25.0;  // [s]: covers the step schedule of Fig. 9 (last step at 20 s)
  bool noisy = false;      // add problem.measurement_noise to y
  std::uint64_t seed = 1;  // of the noise
};

// What one run of estimation_result measures, by the definitions `simulate` reports for the
// fault scenarios (design/sim/metrics.hpp), so that a requirement stated on those figures is
// judged by the same numbers.
struct EstimationResult {
  double rms = 0.0;       // of f^ - f over every sample of the run
  double rms_from = 0.0;  // over t >= 10 s (metrics.json's fault_rms_error)
  // Per step of the fault: the time from the step until |f^ - f| stays within 5 % of the
  // step's size (metrics.json's fault_settling_times); NaN when it never settles. Empty for
  // a fault without steps.
  std::vector<double> settling_times;
};

// Only observers of the take-off model's sizes (2 states, 1 input, 2 outputs, 1 fault), the
// one the fault scenarios fly. L: n x p, gamma_f = Gamma F: r x p. NaN when the runtime
// observer refuses the configuration.
double estimation_rms(const ObserverProblem& problem, const Eigen::MatrixXd& L, const Eigen::MatrixXd& gamma_f,
                      const FaultSignal& fault, const EstimationRun& run);

// The same run, with every figure of EstimationResult (every entry NaN when the runtime
// observer refuses the configuration).
EstimationResult estimation_result(const ObserverProblem& problem, const Eigen::MatrixXd& L,
                                   const Eigen::MatrixXd& gamma_f, const FaultSignal& fault, const EstimationRun& run);

// True when estimation_rms can simulate the problem's sizes.
bool takeoff_sized(const ObserverProblem& problem);

}  // namespace rotorforge::observer
