#include "design/observer/observer_selection.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "design/common/errors.hpp"
#include "design/observer/estimation_cost.hpp"

namespace rotorforge::observer {

namespace {

std::vector<double> default_gammas() {
  std::vector<double> g;
  for (int k = 4; k <= 20; ++k) g.push_back(std::pow(10.0, k / 4.0));
  return g;
}

// Root of the mean over the signals of each run's mean square error. `slowest_step`, when
// given, gets the latest settling time of any fault with steps (infinity: one never settles).
double pooled_rms(const ObserverProblem& p, const ObserverDesign& d, const std::vector<FaultSignal>& signals,
                  const EstimationRun& run, double* slowest_step = nullptr) {
  double sum = 0.0;
  if (slowest_step) *slowest_step = 0.0;
  for (const FaultSignal& s : signals) {
    const EstimationResult e = estimation_result(p, d.L, d.gamma_f(), s, run);
    sum += e.rms * e.rms;
    if (slowest_step)
      for (const double t : e.settling_times)
        *slowest_step = std::isnan(t) ? std::numeric_limits<double>::infinity() : std::max(*slowest_step, t);
  }
  return std::sqrt(sum / static_cast<double>(signals.size()));
}

// Whether a certified candidate meets every requirement that is set.
bool meets(const EstimationRequirements& req, const SelectionCandidate& c) {
  if (req.step_settling_time && !(c.step_settling_time <= *req.step_settling_time)) return false;
  if (req.sine_rms_error && !(c.sine_error <= *req.sine_rms_error)) return false;
  return true;
}

}  // namespace

ObserverSelection select_observer(const ObserverProblem& base, const SelectionOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!takeoff_sized(base))
    throw InputError("", 0, "observer",
                     "the observer selection simulates the take-off observer of (58)-(60): 2 states, 1 input, 2 "
                     "outputs, 1 fault; this observer has other sizes (use selection: none)");
  const std::vector<double> gammas = options.gammas.empty() ? default_gammas() : options.gammas;
  const std::vector<double> alphas =
      options.decay_rates.empty() ? std::vector<double>{0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0}
                                  : options.decay_rates;
  const std::vector<FaultSignal> signals = selection_signals();
  FaultSignal no_fault{"none", sim::FaultSpec{}};
  // The requirement's sine: Fig. 10's amplitude at the requirement's frequency.
  FaultSignal requirement_sine{"sine", sim::FaultSpec::paper_sine()};
  requirement_sine.base.frequency = base.requirements.sine_frequency;

  ObserverSelection sel;
  sel.requirements = base.requirements;
  for (const FaultSignal& s : signals) sel.signals.push_back(s.name);
  // The least cost among the candidates that meet the requirements, and among all (the
  // fallback when none meets them).
  double best_cost = std::numeric_limits<double>::infinity(), best_any = best_cost;
  std::size_t chosen_any = 0;
  std::optional<ObserverDesign> design_any;
  std::vector<ObserverDesign> designs;
  for (const double alpha : alphas) {
    ObserverProblem p = base;
    p.objective.kind = ObjectiveKind::feasibility;
    p.objective.decay_rate = alpha;
    // The disk sets the observer's bandwidth with alpha: poles of A - L C within [alpha, 3 alpha]
    // of the imaginary axis. The spec's disk bounds the bandwidth against noise; here the
    // simulated noise cost does that, so the disk follows the candidate (the sector stays).
    p.objective.region.disk_center = -2.0 * alpha;
    p.objective.region.disk_radius = alpha;
    // One CSDP solve at this alpha (Gamma is not in the LMIs), certified with the first Gamma.
    p.Gamma = Eigen::MatrixXd::Constant(1, 1, gammas.front());
    std::optional<ObserverDesign> solved;
    std::string why;
    try {
      solved = design_observer(p);
    } catch (const NoSolution& e) {
      why = e.what();
    }
    for (const double gamma : gammas) {
      SelectionCandidate c;
      c.gamma = gamma;
      c.decay_rate = alpha;
      if (!solved) {
        c.rejected = why;
        sel.candidates.push_back(c);
        continue;
      }
      ObserverDesign d = *solved;
      d.problem.Gamma = Eigen::MatrixXd::Constant(1, 1, gamma);
      d.certificate = certify(d.problem, ObserverGains{d.P, d.Y, d.F, d.L}, d.objective_value);
      c.certified = d.certificate.passed;
      if (!c.certified) {
        c.rejected = d.certificate.first_failure + ": " + d.certificate.reason;
        sel.candidates.push_back(c);
        continue;
      }
      EstimationRun noisy{options.duration, true, options.seed}, clean{options.duration, false, options.seed};
      c.noisy_error = pooled_rms(d.problem, d, signals, noisy);
      c.noise_free_error = pooled_rms(d.problem, d, signals, clean, &c.step_settling_time);
      c.noise_error = estimation_rms(d.problem, d.L, d.gamma_f(), no_fault, noisy);
      c.sine_error = estimation_result(d.problem, d.L, d.gamma_f(), requirement_sine, clean).rms_from;
      c.meets_requirements = meets(base.requirements, c);
      if (c.noisy_error < best_any) {
        best_any = c.noisy_error;
        chosen_any = sel.candidates.size();
        design_any = d;
      }
      if (c.meets_requirements && c.noisy_error < best_cost) {
        best_cost = c.noisy_error;
        sel.chosen = sel.candidates.size();
        sel.design = d;
      }
      sel.candidates.push_back(c);
    }
  }
  sel.requirements_met = std::isfinite(best_cost);
  if (!sel.requirements_met && design_any) {
    sel.chosen = chosen_any;
    sel.design = *design_any;
  }
  if (!design_any)
    throw NoSolution("lmi", "no (Gamma, decay rate) candidate of the observer selection has a certified design" +
                                (sel.candidates.empty() ? std::string() : ": " + sel.candidates.front().rejected));
  sel.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sel;
}

}  // namespace rotorforge::observer
