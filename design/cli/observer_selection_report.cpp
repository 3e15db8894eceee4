#include "design/cli/observer_selection_report.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "design/report/gnuplot.hpp"
#include "design/report/number_text.hpp"

namespace rotorforge::cli {

namespace {

std::string num(double v, const char* f = "%.4g") { return report::number_text(v, f); }

std::string noise_text(const Eigen::VectorXd& n) {
  std::string s;
  for (Eigen::Index i = 0; i < n.size(); ++i) s += (i ? ", " : "") + num(n(i));
  return "[" + s + "]";
}

}  // namespace

std::string plot_observer_selection(const std::string& dir, const observer::ObserverSelection& s) {
  {
    std::ofstream csv(dir + "/observer_selection.csv");
    csv << "gamma,decay_rate,certified,noisy_rms_error,noise_free_rms_error,noise_rms_error\n";
    for (const observer::SelectionCandidate& c : s.candidates)
      csv << num(c.gamma, "%.17g") << "," << num(c.decay_rate, "%.17g") << "," << (c.certified ? 1 : 0) << ","
          << num(c.noisy_error, "%.17g") << "," << num(c.noise_free_error, "%.17g") << ","
          << num(c.noise_error, "%.17g") << "\n";
  }
  if (!report::gnuplot_available()) return "";
  const observer::SelectionCandidate& b = s.best();
  // Rows of the chosen decay rate only (the CSV's exact decimal text, compared with a margin).
  const std::string pick = "(abs($2 - " + num(b.decay_rate, "%.17g") + ") < 1e-9 && $3 == 1 ? ";
  std::ostringstream g;
  g << "set terminal pngcairo size 900,600 font 'Sans,10' noenhanced\n"
    << "set output 'observer_selection.png'\nset datafile separator ','\nset datafile columnheaders\n"
    << "set grid\nset logscale xy\nset key top center opaque box\n"
    << "set title " << report::gp_quote("Observer selection: RMS estimation error against Gamma at decay rate " +
                                        num(b.decay_rate) + " 1/s, measurement noise " +
                                        noise_text(s.design.problem.measurement_noise))
    << "\nset xlabel 'Gamma (learning rate of (49))'\nset ylabel 'RMS f_hat - f [m/s^2]'\n"
    << "plot 'observer_selection.csv' using 1:" << pick << "$5 : 1/0) with linespoints lw 2 title 'noise-free (tracking)', "
    << "'' using 1:" << pick << "$6 : 1/0) with linespoints lw 2 title 'noise alone (no fault)', "
    << "'' using 1:" << pick << "$4 : 1/0) with linespoints lw 2 title 'with noise (the cost)', "
    << "'' using 1:" << pick << "(abs($1 / " << num(b.gamma, "%.17g") << " - 1) < 1e-9 ? $4 : 1/0) : 1/0) "
    << "with points pt 7 ps 2.5 lc rgb 'black' title " << report::gp_quote("chosen: Gamma = " + num(b.gamma)) << "\n";
  return report::run_gnuplot(g.str(), dir) ? "observer_selection.png" : "";
}

std::string observer_selection_markdown(const observer::ObserverSelection& s, const std::string& plot) {
  const observer::SelectionCandidate& b = s.best();
  std::size_t certified = 0;
  for (const observer::SelectionCandidate& c : s.candidates) certified += c.certified ? 1 : 0;
  std::ostringstream o;
  o << "### Observer selection by simulated estimation cost\n\n"
    << "Gamma and the decay rate were chosen on a grid of " << s.candidates.size() << " candidates (" << certified
    << " certified; only certified designs are eligible) by the RMS estimation error of the runtime observer over ";
  for (std::size_t i = 0; i < s.signals.size(); ++i) o << (i ? ", " : "") << s.signals[i];
  o << ", with the measurement noise " << noise_text(s.design.problem.measurement_noise) << " (std of z [m], dz [m/s], "
    << "held " << num(s.design.problem.noise_sample_time) << " s). Selection time " << num(s.seconds, "%.2f")
    << " s.\n\n| chosen | value |\n| --- | ---: |\n| Gamma | " << num(b.gamma) << " |\n| decay rate alpha [1/s] | "
    << num(b.decay_rate) << " |\n| RMS error, noise-free [m/s^2] | " << num(b.noise_free_error)
    << " |\n| RMS error, with the spec's noise [m/s^2] | " << num(b.noisy_error)
    << " |\n| RMS error of the noise alone [m/s^2] | " << num(b.noise_error) << " |\n\n"
    << "| Gamma | noise-free | noise alone | with noise |\n| ---: | ---: | ---: | ---: |\n";
  for (const observer::SelectionCandidate& c : s.candidates) {
    if (c.decay_rate != b.decay_rate) continue;
    const bool chosen = &c == &b;
    o << "| " << (chosen ? "**" + num(c.gamma) + "**" : num(c.gamma)) << " | "
      << (c.certified ? num(c.noise_free_error) + " | " + num(c.noise_error) + " | " + num(c.noisy_error)
                      : "not certified: " + c.rejected + " | | ")
      << " |\n";
  }
  o << "\n";
  if (!plot.empty()) o << "![observer selection](" << plot << ")\n\n";
  return o.str();
}

}  // namespace rotorforge::cli
