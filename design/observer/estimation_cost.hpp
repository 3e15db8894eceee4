// How well one observer design estimates one fault: the runtime observer
// (runtime/fault_observer.hpp, exact discretisation at the controller's sample period) reads
// the outputs y = C x of the observer's own linear model (44) driven by the fault, with or
// without the measurement noise of observer.measurement_noise, and the RMS of f^ - f is
// taken over every sample of the run.
//
// The model's input is held at u = 0: (44) and (46) share A, B and the observer's error
// dynamics (48) with (49) do not contain u, so on the take-off model the estimation error of
// a flight is the one of this run. An observer of several fault channels (the all-rotor one,
// rotor_fault_model.hpp) gets the fault on one channel, E's column `channel`, and that
// channel's estimate is scored.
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
  int channel = 0;         // the fault channel the fault enters on and whose estimate is scored
  bool keep_errors = false;  // fill EstimationResult::errors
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
  // f^ - f at every sample (when EstimationRun::keep_errors). The observer and the model are
  // linear, so the error of a noisy run is the noise-free run's plus the error of the noise
  // alone (no fault) with the same seed, sample by sample.
  std::vector<double> errors;
};

// Observers of the take-off model's sizes (2 states, 1 input, 2 outputs, 1 fault), the one
// the fault scenarios fly, and of the all-rotor model's (8 states, 4 inputs, 8 outputs, 4
// faults), the one the rotor-loss scenarios fly. L: n x p, gamma_f = Gamma F: r x p. NaN
// when the runtime observer refuses the configuration or the sizes are others.
double estimation_rms(const ObserverProblem& problem, const Eigen::MatrixXd& L, const Eigen::MatrixXd& gamma_f,
                      const FaultSignal& fault, const EstimationRun& run);

// The same run, with every figure of EstimationResult (every entry NaN when the runtime
// observer refuses the configuration).
EstimationResult estimation_result(const ObserverProblem& problem, const Eigen::MatrixXd& L,
                                   const Eigen::MatrixXd& gamma_f, const FaultSignal& fault, const EstimationRun& run);

// The sizes estimation_rms can simulate: the take-off observer's, the all-rotor observer's.
bool takeoff_sized(const ObserverProblem& problem);
bool rotor_sized(const ObserverProblem& problem);

}  // namespace rotorforge::observer
