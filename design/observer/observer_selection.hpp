// Choosing the fault observer by simulated estimation cost: the learning rate Gamma of (49),
// the least decay rate alpha of the LMI design (He(P A - Y C) + 2 alpha P < 0 with (51), with
// a pole disk that follows alpha) and the LMI objective at that alpha (any solution, or the
// least bound on the gain L) are picked on a grid by the estimation error the runtime
// observer makes on a set of faults (fault_signals.hpp) under the spec's measurement noise
// (observer.measurement_noise).
//
// A high Gamma tracks a changing fault closely and amplifies the noise; the grid shows that
// trade-off and the cost, the mean squared estimation error over the signals with noise,
// picks a point on it. Only certified designs are eligible: every candidate is a design of
// the LMI layer (design_observer.hpp: CSDP, then the certificate of certificate.hpp,
// discrete map included), and one whose certificate fails is reported and skipped. Gamma
// does not enter the LMIs of (51) (nor the fast law's, design_lmis.hpp), so one CSDP solve
// per (alpha, objective) serves every Gamma; each candidate is certified with its own Gamma,
// since the discrete certificate depends on Gamma F.
//
// An observer with r > 1 fault channels (the all-rotor observer, rotor_fault_model.hpp) has
// one Gamma per channel, Gamma = diag(g_1..g_r): select_channel_gammas chooses each g_c by
// the same cost on faults entering on channel c.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "design/lmi/design_observer.hpp"

namespace rotorforge::observer {

struct SelectionOptions {
  std::vector<double> gammas;       // empty: 10^(k/4), k = 4..20 (10 to 1e5)
  std::vector<double> decay_rates;  // empty: 0.5, 1, 2, ..., 64 [1/s] (select_observer)
  // LMI objectives tried at each decay rate (select_observer): feasibility (the decay rate
  // and the pole region only) and min_gain (the same, with the least t such that ||Y|| <= t,
  // so ||L|| <= t since P >= I). Empty: both.
  std::vector<ObjectiveKind> objectives;
  double duration = 25.0;           // [s] of each simulated fault
  std::uint64_t seed = 1;           // of the noise (the same for every candidate)
};

struct SelectionCandidate {
  int channel = 0;  // the fault channel this Gamma is for (select_channel_gammas); 0 for r = 1
  double gamma = 0.0, decay_rate = 0.0;
  ObjectiveKind objective = ObjectiveKind::feasibility;  // of the LMI solve at decay_rate
  bool certified = false;
  std::string rejected;  // why not, when not certified
  // RMS of f^ - f over the signals (root of the mean of their mean squares) [units of f].
  double noisy_error = 0.0;       // with the measurement noise: the cost
  double noise_free_error = 0.0;  // without it
  double noise_error = 0.0;       // with the noise and no fault: what the noise alone makes
  // The figures of observer.requirements, noise-free (EstimationResult's definitions): the
  // slowest step of Fig. 9's schedule to settle (infinity when one never does) and the RMS
  // error over t >= 10 s on 1.5 sin(w t) at the requirement's w.
  double step_settling_time = 0.0;  // [s]
  double sine_error = 0.0;
  double gain_norm = 0.0;           // ||L||, the largest singular value of the observer gain (52)
  bool meets_requirements = false;  // certified and every requirement met (true when none is set)
};

struct ObserverSelection {
  ObserverDesign design;  // the chosen candidate's design (certified)
  std::vector<SelectionCandidate> candidates;
  std::size_t chosen = 0;  // index into candidates (select_channel_gammas: channel 1's)
  // Per fault channel: the chosen candidate (index into candidates), and its figures on the
  // design that ships (all channels at their chosen Gamma). One entry for r = 1.
  std::vector<std::size_t> channel_chosen;
  std::vector<SelectionCandidate> channels;
  std::vector<std::string> signals;
  EstimationRequirements requirements;  // the problem's (observer.requirements)
  // Some certified candidate met every requirement, and the chosen one is the least cost of
  // those; false: none did, and the chosen one is the least cost of all (the design warns).
  // Per channel: every channel's choice meets them.
  bool requirements_met = true;
  double seconds = 0.0;  // wall time of the whole selection
  const SelectionCandidate& best() const { return candidates[chosen]; }
};

// base: the spec's observer problem (take-off sized: estimation_cost.hpp). Its law, sigma,
// sample period, measurement noise and damping sector are kept; Gamma, the decay rate alpha
// and the LMI objective at alpha are chosen, and the pole disk follows alpha (center
// -2 alpha, radius alpha: the poles of A - L C within [alpha, 3 alpha] of the imaginary
// axis). With observer.requirements the candidates that meet them compete; when none does,
// the least cost of all is chosen and requirements_met is false. Throws InputError for a
// problem of other sizes and NoSolution("lmi", ...) when no candidate is certified.
ObserverSelection select_observer(const ObserverProblem& base, const SelectionOptions& options = {});

// Gamma per fault channel for an observer of r channels (take-off or all-rotor sized): the
// LMIs of base (its objective, decay rate and pole region) are solved once; then, channel by
// channel, g_c runs over the grid with the other channels at their current values (the base's
// Gamma to begin with), each candidate certified with its own Gamma and simulated on the
// signals entering on channel c (E's column c, that channel's estimate scored; the noise on
// every output), and the least noisy cost among the certified candidates that meet
// base.requirements is kept (the least of all when none does: requirements_met false). The
// chosen Gammas together are certified again (NoSolution("certificate") when they fail) and
// `channels` holds their figures on that design. Throws InputError for other sizes and
// NoSolution when the LMIs have no solution or a channel has no certified candidate.
ObserverSelection select_channel_gammas(const ObserverProblem& base, const SelectionOptions& options = {});

}  // namespace rotorforge::observer
