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

bool same_fault(const FaultSignal& a, const FaultSignal& b) {
  return a.base.kind == b.base.kind && a.base.amplitude == b.base.amplitude && a.base.frequency == b.base.frequency &&
         a.base.times == b.base.times && a.base.levels == b.base.levels && a.ramp_slope == b.ramp_slope &&
         a.ramp_start == b.ramp_start;
}

// Whether a certified candidate meets every requirement that is set.
bool meets(const EstimationRequirements& req, const SelectionCandidate& c) {
  if (req.step_settling_time && !(c.step_settling_time <= *req.step_settling_time)) return false;
  if (req.sine_rms_error && !(c.sine_error <= *req.sine_rms_error)) return false;
  return true;
}

double spectral_norm(const Eigen::MatrixXd& m) {
  return m.size() == 0 ? 0.0 : Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues()(0);
}

// The faults every candidate is simulated on, and the runs' settings.
struct Bench {
  std::vector<FaultSignal> signals = selection_signals();
  FaultSignal no_fault{"none", sim::FaultSpec{}};
  FaultSignal requirement_sine{"sine", sim::FaultSpec::paper_sine()};
  EstimationRequirements requirements;
  SelectionOptions options;

  Bench(const ObserverProblem& base, const SelectionOptions& o) : requirements(base.requirements), options(o) {
    // The requirement's sine: Fig. 10's amplitude at the requirement's frequency.
    requirement_sine.base.frequency = base.requirements.sine_frequency;
  }

  // The figures of a certified candidate, its fault on `channel` (the estimate of that
  // channel is scored; the noise is on every output).
  //
  // The pooled errors are the root of the mean over the signals of each run's mean square
  // error; the slowest step is the latest settling time of any fault with steps (infinity: one
  // never settles). One noise-free run per signal and one run of the noise alone: by
  // linearity (estimation_cost.hpp) each signal's noisy error is the sum of the two.
  void evaluate(SelectionCandidate& c, const ObserverDesign& d, int channel) const {
    const EstimationRun noisy{options.duration, true, options.seed, channel, true},
        clean{options.duration, false, options.seed, channel, true};
    const Eigen::MatrixXd gf = d.gamma_f();
    const EstimationResult noise = estimation_result(d.problem, d.L, gf, no_fault, noisy);
    c.noise_error = noise.rms;
    double clean_sum = 0.0, noisy_sum = 0.0;
    bool sine_seen = false;
    c.step_settling_time = 0.0;
    for (const FaultSignal& s : signals) {
      const EstimationResult e = estimation_result(d.problem, d.L, gf, s, clean);
      clean_sum += e.rms * e.rms;
      double sq = 0.0;
      const std::size_t n = std::min(e.errors.size(), noise.errors.size());
      for (std::size_t k = 0; k < n; ++k) sq += (e.errors[k] + noise.errors[k]) * (e.errors[k] + noise.errors[k]);
      noisy_sum += n ? sq / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
      for (const double t : e.settling_times)
        c.step_settling_time =
            std::isnan(t) ? std::numeric_limits<double>::infinity() : std::max(c.step_settling_time, t);
      if (!sine_seen && same_fault(s, requirement_sine)) {
        c.sine_error = e.rms_from;
        sine_seen = true;
      }
    }
    const double count = static_cast<double>(signals.size());
    c.noise_free_error = std::sqrt(clean_sum / count);
    c.noisy_error = std::sqrt(noisy_sum / count);
    if (!sine_seen) c.sine_error = estimation_result(d.problem, d.L, gf, requirement_sine, clean).rms_from;
    c.gain_norm = spectral_norm(d.L);
    c.meets_requirements = meets(requirements, c);
  }
};

// The least noisy cost among the candidates [from, to) that meet the requirements, else among
// all certified ones; nullopt when none is certified. `met` says which.
std::optional<std::size_t> cheapest(const std::vector<SelectionCandidate>& cs, std::size_t from, std::size_t to,
                                    bool* met) {
  std::optional<std::size_t> best, best_any;
  for (std::size_t i = from; i < to; ++i) {
    if (!cs[i].certified) continue;
    if (!best_any || cs[i].noisy_error < cs[*best_any].noisy_error) best_any = i;
    if (cs[i].meets_requirements && (!best || cs[i].noisy_error < cs[*best].noisy_error)) best = i;
  }
  *met = best.has_value();
  return best ? best : best_any;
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
  const std::vector<ObjectiveKind> objectives =
      options.objectives.empty() ? std::vector<ObjectiveKind>{ObjectiveKind::feasibility, ObjectiveKind::min_gain}
                                 : options.objectives;
  const Bench bench(base, options);

  ObserverSelection sel;
  sel.requirements = base.requirements;
  for (const FaultSignal& s : bench.signals) sel.signals.push_back(s.name);
  // Each candidate's certified design, to hand over the chosen one.
  std::vector<std::optional<ObserverDesign>> designs;
  for (const double alpha : alphas) {
    for (const ObjectiveKind objective : objectives) {
      ObserverProblem p = base;
      // feasibility: any solution with the decay rate and the pole region; min_gain: the one
      // with the least bound t on ||Y|| (design_lmis.cpp), so ||L|| = ||P^-1 Y|| <= t since
      // P >= I: a smaller gain on the measurements, less noise passed on (46).
      p.objective.kind = objective;
      p.objective.decay_rate = alpha;
      // The disk sets the observer's bandwidth with alpha: poles of A - L C within [alpha, 3 alpha]
      // of the imaginary axis. The spec's disk bounds the bandwidth against noise; here the
      // simulated noise cost does that, so the disk follows the candidate (the sector stays).
      p.objective.region.disk_center = -2.0 * alpha;
      p.objective.region.disk_radius = alpha;
      // One CSDP solve at this alpha and objective (Gamma is not in the LMIs), certified with
      // the first Gamma.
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
        c.objective = objective;
        if (!solved) {
          c.rejected = why;
          sel.candidates.push_back(c);
          designs.emplace_back();
          continue;
        }
        ObserverDesign d = *solved;
        d.problem.Gamma = Eigen::MatrixXd::Constant(1, 1, gamma);
        d.certificate = certify(d.problem, ObserverGains{d.P, d.Y, d.F, d.L}, d.objective_value);
        c.certified = d.certificate.passed;
        if (!c.certified) {
          c.rejected = d.certificate.first_failure + ": " + d.certificate.reason;
          sel.candidates.push_back(c);
          designs.emplace_back();
          continue;
        }
        bench.evaluate(c, d, 0);
        sel.candidates.push_back(c);
        designs.emplace_back(std::move(d));
      }
    }
  }
  const std::optional<std::size_t> chosen = cheapest(sel.candidates, 0, sel.candidates.size(), &sel.requirements_met);
  if (!chosen)
    throw NoSolution("lmi", "no (Gamma, decay rate) candidate of the observer selection has a certified design" +
                                (sel.candidates.empty() ? std::string() : ": " + sel.candidates.front().rejected));
  sel.chosen = *chosen;
  sel.design = *designs[*chosen];
  sel.channel_chosen = {sel.chosen};
  sel.channels = {sel.best()};
  sel.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sel;
}

ObserverSelection select_channel_gammas(const ObserverProblem& base, const SelectionOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!takeoff_sized(base) && !rotor_sized(base))
    throw InputError("", 0, "observer",
                     "the per-channel selection simulates the take-off observer (2 states, 1 fault) or the all-rotor "
                     "observer (8 states, 4 faults); this observer has other sizes");
  const std::vector<double> gammas = options.gammas.empty() ? default_gammas() : options.gammas;
  const Bench bench(base, options);
  const int r = static_cast<int>(base.E.cols());

  ObserverSelection sel;
  sel.requirements = base.requirements;
  for (const FaultSignal& s : bench.signals) sel.signals.push_back(s.name);
  // One LMI design for every candidate (Gamma enters neither (51) nor the fast law's
  // condition), certified with the base's Gamma, where the search starts.
  const ObserverDesign solved = design_observer(base);
  Eigen::MatrixXd gamma = base.Gamma;
  // A coordinate search, one pass: channel c's Gamma is chosen on faults on channel c, the
  // other channels at their current values (the earlier ones chosen, the later ones the
  // base's). The model's channels are nearly decoupled (rotor_fault_model.hpp: one input per
  // angular rate and the vertical velocity), so one pass is the per-channel choice.
  for (int ch = 0; ch < r; ++ch) {
    const std::size_t from = sel.candidates.size();
    for (const double g : gammas) {
      SelectionCandidate c;
      c.channel = ch;
      c.gamma = g;
      c.decay_rate = solved.problem.objective.kind == ObjectiveKind::decay_rate ? solved.objective_value
                                                                                 : solved.problem.objective.decay_rate;
      c.objective = solved.problem.objective.kind;
      ObserverDesign d = solved;
      d.problem.Gamma = gamma;
      d.problem.Gamma(ch, ch) = g;
      // Each candidate certified with its own Gamma: the discrete map exp(h Ac) depends on Gamma F.
      d.certificate = certify(d.problem, ObserverGains{d.P, d.Y, d.F, d.L}, d.objective_value);
      c.certified = d.certificate.passed;
      if (c.certified)
        bench.evaluate(c, d, ch);
      else
        c.rejected = d.certificate.first_failure + ": " + d.certificate.reason;
      sel.candidates.push_back(c);
    }
    bool met = false;
    const std::optional<std::size_t> pick = cheapest(sel.candidates, from, sel.candidates.size(), &met);
    if (!pick)
      throw NoSolution("lmi", "no Gamma of fault channel " + std::to_string(ch + 1) +
                                  " has a certified design: " + sel.candidates[from].rejected);
    gamma(ch, ch) = sel.candidates[*pick].gamma;
    sel.channel_chosen.push_back(*pick);
  }
  // The chosen Gammas together are a design of their own: certified, and their figures
  // measured again (each channel's figures above were taken with the later channels at the
  // base's Gamma).
  ObserverDesign d = solved;
  d.problem.Gamma = gamma;
  d.certificate = certify(d.problem, ObserverGains{d.P, d.Y, d.F, d.L}, d.objective_value);
  if (!d.certificate.passed)
    throw NoSolution("certificate", "the per-channel Gammas chosen together fail the certificate: " +
                                        d.certificate.first_failure + ": " + d.certificate.reason);
  sel.requirements_met = true;
  for (int ch = 0; ch < r; ++ch) {
    SelectionCandidate c = sel.candidates[sel.channel_chosen[static_cast<std::size_t>(ch)]];
    bench.evaluate(c, d, ch);
    sel.requirements_met = sel.requirements_met && c.meets_requirements;
    sel.channels.push_back(c);
  }
  sel.design = d;
  sel.chosen = sel.channel_chosen.front();
  sel.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sel;
}

}  // namespace rotorforge::observer
