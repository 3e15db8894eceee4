#include "design/observer/observer_selection.hpp"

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

// Root of the mean over the signals of each run's mean square error.
double pooled_rms(const ObserverProblem& p, const ObserverDesign& d, const std::vector<FaultSignal>& signals,
                  const EstimationRun& run) {
  double sum = 0.0;
  for (const FaultSignal& s : signals) {
    const double e = estimation_rms(p, d.L, d.gamma_f(), s, run);
    sum += e * e;
  }
  return std::sqrt(sum / static_cast<double>(signals.size()));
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

  ObserverSelection sel;
  for (const FaultSignal& s : signals) sel.signals.push_back(s.name);
  double best_cost = std::numeric_limits<double>::infinity();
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
      c.noise_free_error = pooled_rms(d.problem, d, signals, clean);
      c.noise_error = estimation_rms(d.problem, d.L, d.gamma_f(), no_fault, noisy);
      if (c.noisy_error < best_cost) {
        best_cost = c.noisy_error;
        sel.chosen = sel.candidates.size();
        sel.design = d;
      }
      sel.candidates.push_back(c);
    }
  }
  if (!std::isfinite(best_cost))
    throw NoSolution("lmi", "no (Gamma, decay rate) candidate of the observer selection has a certified design" +
                                (sel.candidates.empty() ? std::string() : ": " + sel.candidates.front().rejected));
  sel.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sel;
}

}  // namespace rotorforge::observer
