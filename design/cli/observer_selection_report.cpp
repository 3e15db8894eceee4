#include "design/cli/observer_selection_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "design/report/gnuplot.hpp"
#include "design/report/number_text.hpp"

namespace rotorforge::cli {

namespace {


std::string noise_text(const Eigen::VectorXd& n) {
  std::string s;
  for (Eigen::Index i = 0; i < n.size(); ++i) s += (i ? ", " : "") + report::number_text(n(i));
  return "[" + s + "]";
}

std::string settling_text(double t) { return std::isfinite(t) ? report::number_text(t) : "never"; }

// The LMI objective of a candidate at its decay rate, as the report names it.
std::string objective_text(observer::ObjectiveKind k) {
  return k == observer::ObjectiveKind::min_gain ? "decay + min gain" : "decay only";
}

std::string requirement_text(const observer::EstimationRequirements& r) {
  std::string s;
  if (r.step_settling_time) s += "every step settles within " + report::number_text(*r.step_settling_time) + " s";
  if (r.sine_rms_error)
    s += (s.empty() ? "" : ", ") + std::string("RMS error <= ") + report::number_text(*r.sine_rms_error) +
         " on 1.5 sin(" + report::number_text(r.sine_frequency) + " t) over t >= 10 s";
  return s;
}

}  // namespace

std::string plot_observer_selection(const std::string& dir, const observer::ObserverSelection& s) {
  {
    std::ofstream csv(dir + "/observer_selection.csv");
    csv << "gamma,decay_rate,certified,noisy_rms_error,noise_free_rms_error,noise_rms_error,step_settling_time,"
           "sine_rms_error,meets_requirements,min_gain,gain_norm\n";
    for (const observer::SelectionCandidate& c : s.candidates)
      csv << report::number_text(c.gamma, "%.17g", "nan") << "," << report::number_text(c.decay_rate, "%.17g", "nan") << "," << (c.certified ? 1 : 0) << ","
          << report::number_text(c.noisy_error, "%.17g", "nan") << "," << report::number_text(c.noise_free_error, "%.17g", "nan") << ","
          << report::number_text(c.noise_error, "%.17g", "nan") << ","
          << (std::isinf(c.step_settling_time) ? std::string("inf") : report::number_text(c.step_settling_time, "%.17g", "nan"))
          << "," << report::number_text(c.sine_error, "%.17g", "nan") << "," << (c.meets_requirements ? 1 : 0) << ","
          << (c.objective == observer::ObjectiveKind::min_gain ? 1 : 0) << ","
          << report::number_text(c.gain_norm, "%.17g", "nan") << "\n";
  }
  if (!report::gnuplot_available()) return "";
  const observer::SelectionCandidate& b = s.best();
  // Rows of the chosen decay rate only (the CSV's exact decimal text, compared with a margin).
  const std::string pick = "(abs($2 - " + report::number_text(b.decay_rate, "%.17g") + ") < 1e-9 && $3 == 1 && $10 == " +
                           (b.objective == observer::ObjectiveKind::min_gain ? "1" : "0") + " ? ";
  std::ostringstream g;
  g << "set terminal pngcairo size 900,600 font 'Sans,10' noenhanced\n"
    << "set output 'observer_selection.png'\nset datafile separator ','\nset datafile columnheaders\n"
    << "set grid\nset logscale xy\nset key top center opaque box\n"
    << "set title " << report::gp_quote("Observer selection: RMS estimation error against Gamma at decay rate " +
                                        report::number_text(b.decay_rate) + " 1/s (" + objective_text(b.objective) + "), measurement noise " +
                                        noise_text(s.design.problem.measurement_noise))
    << "\nset xlabel 'Gamma (learning rate of (49))'\nset ylabel 'RMS f_hat - f [m/s^2]'\n"
    << "plot 'observer_selection.csv' using 1:" << pick << "$5 : 1/0) with linespoints lw 2 title 'noise-free (tracking)', "
    << "'' using 1:" << pick << "$6 : 1/0) with linespoints lw 2 title 'noise alone (no fault)', "
    << "'' using 1:" << pick << "$4 : 1/0) with linespoints lw 2 title 'with noise (the cost)', "
    << "'' using 1:" << pick << "(abs($1 / " << report::number_text(b.gamma, "%.17g") << " - 1) < 1e-9 ? $4 : 1/0) : 1/0) "
    << "with points pt 7 ps 2.5 lc rgb 'black' title " << report::gp_quote("chosen: Gamma = " + report::number_text(b.gamma)) << "\n";
  return report::run_gnuplot(g.str(), dir) ? "observer_selection.png" : "";
}

std::string observer_selection_markdown(const observer::ObserverSelection& s, const std::string& plot) {
  const observer::SelectionCandidate& b = s.best();
  std::size_t certified = 0;
  for (const observer::SelectionCandidate& c : s.candidates) certified += c.certified ? 1 : 0;
  std::ostringstream o;
  o << "### Observer selection by simulated estimation cost\n\n"
    << "Gamma, the decay rate and the LMI objective at that rate (decay only: any solution with the decay rate and the "
       "pole region; decay + min gain: the one with the least bound t on ||Y||, so ||L|| <= t since P >= I) were chosen "
       "on a grid of " << s.candidates.size() << " candidates (" << certified
    << " certified; only certified designs are eligible) by the RMS estimation error of the runtime observer over ";
  for (std::size_t i = 0; i < s.signals.size(); ++i) o << (i ? ", " : "") << s.signals[i];
  o << ", with the measurement noise " << noise_text(s.design.problem.measurement_noise) << " (std of z [m], dz [m/s], "
    << "held " << report::number_text(s.design.problem.noise_sample_time) << " s). Selection time " << report::number_text(s.seconds, "%.2f")
    << " s.\n\n| chosen | value |\n| --- | ---: |\n| Gamma | " << report::number_text(b.gamma) << " |\n| decay rate alpha [1/s] | "
    << report::number_text(b.decay_rate) << " |\n| LMI objective | " << objective_text(b.objective) << " |\n| ||L|| | "
    << report::number_text(b.gain_norm) << " |\n| RMS error, noise-free [m/s^2] | " << report::number_text(b.noise_free_error)
    << " |\n| RMS error, with the spec's noise [m/s^2] | " << report::number_text(b.noisy_error)
    << " |\n| RMS error of the noise alone [m/s^2] | " << report::number_text(b.noise_error)
    << " |\n| slowest step to settle (5 %), noise-free [s] | " << settling_text(b.step_settling_time)
    << " |\n| RMS error on 1.5 sin(" << report::number_text(s.requirements.sine_frequency) << " t), t >= 10 s, noise-free [m/s^2] | "
    << report::number_text(b.sine_error) << " |\n\n";
  if (s.requirements.any()) {
    std::size_t meeting = 0;
    for (const observer::SelectionCandidate& c : s.candidates) meeting += c.meets_requirements ? 1 : 0;
    o << "Requirements (observer.requirements, judged noise-free): " << requirement_text(s.requirements) << ". "
      << meeting << " certified candidates meet them; ";
    if (s.requirements_met)
      o << "the chosen one has the least cost with noise among those (without the requirements the least cost of all "
           "would be chosen: see the table).\n\n";
    else
      o << "**none does**, so the least cost of all was chosen and the requirements are **not met** by this design.\n\n";
  }
  o << "Candidates at the chosen decay rate, both LMI objectives (RMS errors in m/s^2; settling and sine error "
       "noise-free):\n\n"
    << "| Gamma | LMI objective | ||L|| | noise-free | noise alone | with noise | slowest step [s] | sine error |"
    << (s.requirements.any() ? " meets |\n| ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n"
                             : "\n| ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (const observer::SelectionCandidate& c : s.candidates) {
    if (c.decay_rate != b.decay_rate) continue;
    const bool chosen = &c == &b;
    o << "| " << (chosen ? "**" + report::number_text(c.gamma) + "**" : report::number_text(c.gamma)) << " | "
      << objective_text(c.objective) << " | " << (c.certified ? report::number_text(c.gain_norm) : "") << " | ";
    if (c.certified)
      o << report::number_text(c.noise_free_error) << " | " << report::number_text(c.noise_error) << " | "
        << report::number_text(c.noisy_error) << " | " << settling_text(c.step_settling_time) << " | "
        << report::number_text(c.sine_error) << " |" << (s.requirements.any() ? (c.meets_requirements ? " yes |" : " no |") : "");
    else
      o << "not certified: " << c.rejected << " | | | | |" << (s.requirements.any() ? " |" : "");
    o << "\n";
  }
  if (s.requirements.any()) {
    // The other decay rates hold the candidates that met the requirements when the chosen
    // rate's row does not show why the choice moved.
    o << "\nEvery decay rate and LMI objective, the least cost with noise among the candidates that meet the "
         "requirements:\n\n"
      << "| decay rate [1/s] | LMI objective | Gamma | ||L|| | with noise | slowest step [s] | sine error |\n"
         "| ---: | --- | ---: | ---: | ---: | ---: | ---: |\n";
    std::vector<std::pair<double, observer::ObjectiveKind>> rows;
    for (const observer::SelectionCandidate& c : s.candidates)
      if (std::find(rows.begin(), rows.end(), std::make_pair(c.decay_rate, c.objective)) == rows.end())
        rows.emplace_back(c.decay_rate, c.objective);
    for (const auto& [a, k] : rows) {
      const observer::SelectionCandidate* best = nullptr;
      for (const observer::SelectionCandidate& c : s.candidates)
        if (c.decay_rate == a && c.objective == k && c.meets_requirements && (!best || c.noisy_error < best->noisy_error))
          best = &c;
      o << "| " << report::number_text(a) << " | " << objective_text(k) << " | ";
      if (best)
        o << report::number_text(best->gamma) << " | " << report::number_text(best->gain_norm) << " | "
          << report::number_text(best->noisy_error) << " | " << settling_text(best->step_settling_time) << " | "
          << report::number_text(best->sine_error) << " |\n";
      else
        o << "none meets them | | | | |\n";
    }
  }
  o << "\n";
  if (!plot.empty()) o << "![observer selection](" << plot << ")\n\n";
  return o.str();
}

std::string rotor_gamma_markdown(const observer::ObserverSelection& s) {
  static const char* const kChannel[] = {"U1 (roll) [rad/s^2]", "U2 (pitch) [rad/s^2]", "U3 (yaw) [rad/s^2]",
                                         "vertical acceleration [m/s^2]"};
  std::size_t certified = 0;
  for (const observer::SelectionCandidate& c : s.candidates) certified += c.certified ? 1 : 0;
  std::ostringstream o;
  o << "### All-rotor observer: Gamma per fault channel\n\n"
    << "Each fault channel's learning rate (Gamma = diag) was chosen by the RMS estimation error of the runtime "
       "observer on faults entering on that channel (";
  for (std::size_t i = 0; i < s.signals.size(); ++i) o << (i ? ", " : "") << s.signals[i];
  o << "), one channel after the other with the others at their current Gamma, with the controller's measurement noise "
    << noise_text(s.design.problem.measurement_noise)
    << " (std of phi, dphi, theta, dtheta, psi, dpsi, z, dz: verification.sensor_noise, white at the sample period). "
    << s.candidates.size() << " candidates, " << certified << " certified (only certified ones are eligible)";
  if (s.requirements.any()) o << "; required noise-free: " << requirement_text(s.requirements);
  o << ". Selection time " << report::number_text(s.seconds, "%.2f") << " s. Figures of the shipped design (all "
    << "channels at their chosen Gamma), RMS errors in the channel's units:\n\n"
    << "| channel | Gamma | noise-free | with noise | noise alone | slowest step [s] |"
    << (s.requirements.any() ? " meets |\n| --- | ---: | ---: | ---: | ---: | ---: | --- |\n"
                             : "\n| --- | ---: | ---: | ---: | ---: | ---: |\n");
  for (std::size_t i = 0; i < s.channels.size(); ++i) {
    const observer::SelectionCandidate& c = s.channels[i];
    o << "| " << (i < 4 ? std::string(kChannel[i]) : std::to_string(i + 1)) << " | " << report::number_text(c.gamma)
      << " | " << report::number_text(c.noise_free_error) << " | " << report::number_text(c.noisy_error) << " | "
      << report::number_text(c.noise_error) << " | " << settling_text(c.step_settling_time) << " |"
      << (s.requirements.any() ? (c.meets_requirements ? " yes |" : " **no** |") : "") << "\n";
  }
  o << "\n";
  if (!s.requirements_met)
    o << "**Not every channel meets the requirement**: those channels took the least cost of all their candidates.\n\n";
  return o.str();
}

}  // namespace rotorforge::cli
