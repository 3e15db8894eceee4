// Choosing the fault observer by simulated estimation cost: the learning rate Gamma of (49)
// and the least decay rate alpha of the LMI design (He(P A - Y C) + 2 alpha P < 0 with (51),
// with a pole disk that follows alpha) are picked on a grid by the estimation error the runtime observer makes on a set of faults
// (fault_signals.hpp) under the spec's measurement noise (observer.measurement_noise).
//
// A high Gamma tracks a changing fault closely and amplifies the noise; the grid shows that
// trade-off and the cost, the mean squared estimation error over the signals with noise,
// picks a point on it. Only certified designs are eligible: every (Gamma, alpha) pair is a
// design of the LMI layer (design_observer.hpp: CSDP, then the certificate of
// certificate.hpp, discrete map included), and a pair whose certificate fails is reported and
// skipped. Gamma does not enter the LMIs of (51) (nor the fast law's, design_lmis.hpp), so one
// CSDP solve per alpha serves every Gamma; each pair is certified with its own Gamma, since
// the discrete certificate depends on Gamma F.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "design/lmi/design_observer.hpp"

namespace rotorforge::observer {

struct SelectionOptions {
  std::vector<double> gammas;       // empty: 10^(k/4), k = 4..20 (10 to 1e5)
  std::vector<double> decay_rates;  // empty: 0.5, 1, 2, ..., 64 [1/s]
  double duration = 25.0;           // [s] of each simulated fault
  std::uint64_t seed = 1;           // of the noise (the same for every candidate)
};

struct SelectionCandidate {
  double gamma = 0.0, decay_rate = 0.0;
  bool certified = false;
  std::string rejected;  // why not, when not certified
  // RMS of f^ - f over the signals (root of the mean of their mean squares) [m/s^2].
  double noisy_error = 0.0;       // with the measurement noise: the cost
  double noise_free_error = 0.0;  // without it
  double noise_error = 0.0;       // with the noise and no fault: what the noise alone makes
  // The figures of observer.requirements, noise-free (EstimationResult's definitions): the
  // slowest step of Fig. 9's schedule to settle (infinity when one never does) and the RMS
  // error over t >= 10 s on 1.5 sin(w t) at the requirement's w.
  double step_settling_time = 0.0;  // [s]
  double sine_error = 0.0;
  bool meets_requirements = false;  // certified and every requirement met (true when none is set)
};

struct ObserverSelection {
  ObserverDesign design;  // the chosen candidate's design (certified)
  std::vector<SelectionCandidate> candidates;
  std::size_t chosen = 0;  // index into candidates
  std::vector<std::string> signals;
  EstimationRequirements requirements;  // the problem's (observer.requirements)
  // Some certified candidate met every requirement, and the chosen one is the least cost of
  // those; false: none did, and the chosen one is the least cost of all (the design warns).
  bool requirements_met = true;
  double seconds = 0.0;  // wall time of the whole selection
  const SelectionCandidate& best() const { return candidates[chosen]; }
};

// base: the spec's observer problem (take-off sized: estimation_cost.hpp). Its law, sigma,
// sample period, measurement noise and damping sector are kept; Gamma and the decay rate
// alpha are chosen, the objective becomes `feasibility` at alpha and the pole disk follows
// alpha (center -2 alpha, radius alpha: the poles of A - L C within [alpha, 3 alpha] of the
// imaginary axis). With observer.requirements the candidates that meet them compete; when
// none does, the least cost of all is chosen and requirements_met is false. Throws InputError for a
// problem of other sizes and NoSolution("lmi", ...) when no candidate is certified.
ObserverSelection select_observer(const ObserverProblem& base, const SelectionOptions& options = {});

}  // namespace rotorforge::observer
