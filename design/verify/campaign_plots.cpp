#include "design/verify/campaign_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "design/report/gnuplot.hpp"

namespace rotorforge::verify {

namespace {

std::string gp_header(int w, int h) {
  std::ostringstream s;
  s << "set terminal pngcairo size " << w << "," << h << " font 'Sans,10' noenhanced\n"
    << "set datafile separator ','\nset grid\nset key top right\n";
  return s.str();
}

}  // namespace

std::vector<std::string> varied_parameters(const std::vector<DrawResult>& results) {
  std::vector<std::string> out;
  if (results.empty()) return out;
  const auto first = results.front().parameters.to_array();
  for (int i = 0; i < DrawParameters::kSize; ++i) {
    bool varies = false;
    for (const DrawResult& r : results) varies = varies || r.parameters.to_array()[static_cast<std::size_t>(i)] != first[static_cast<std::size_t>(i)];
    if (varies) out.push_back(DrawParameters::names()[static_cast<std::size_t>(i)]);
  }
  return out;
}

std::vector<std::string> plot_campaign(const std::string& dir, const std::vector<DrawResult>& results,
                                       const spec::VerificationSettings& v, const std::string& prefix) {
  std::vector<std::string> written;
  if (results.empty()) return written;
  // plots.csv: draw, passed, worst RMS (diverged draws: NaN, drawn at the top as failures),
  // then every parameter in draws.csv order.
  double top = 0;
  for (const DrawResult& r : results)
    if (std::isfinite(r.worst_rms())) top = std::max(top, r.worst_rms());
  top = std::max(top, v.max_rms_position_error) * 1.1;
  {
    std::ofstream f(dir + "/" + prefix + "plots.csv", std::ios::binary);
    f << "draw,passed,worst_rms_position_error,plotted_error";
    for (const char* n : DrawParameters::names()) f << "," << n;
    f << "\n";
    char buf[32];
    for (const DrawResult& r : results) {
      const double e = r.worst_rms();
      f << r.index << "," << (r.passed() ? 1 : 0) << ",";
      std::snprintf(buf, sizeof buf, "%.17g", std::isfinite(e) ? e : NAN);
      f << buf << ",";
      std::snprintf(buf, sizeof buf, "%.17g", std::isfinite(e) ? e : top);
      f << buf;
      for (double x : r.parameters.to_array()) {
        std::snprintf(buf, sizeof buf, "%.17g", x);
        f << "," << buf;
      }
      f << "\n";
    }
  }
  if (!report::gnuplot_available()) {
    std::fprintf(stderr, "verify: gnuplot not found; the campaign's plots are skipped\n");
    return written;
  }
  const std::string data = report::gp_quote(prefix + "plots.csv");
  char crit[64];
  std::snprintf(crit, sizeof crit, "%.17g", v.max_rms_position_error);
  {
    // Histogram: 30 bins over [0, the largest finite error].
    const std::string png = prefix + "rms_histogram.png";
    std::ostringstream s;
    s << gp_header(900, 520) << "set output " << report::gp_quote(png) << "\n"
      << "set title " << report::gp_quote("Worst RMS position error of each draw (" + std::to_string(results.size()) +
                                           " draws; diverged draws left out)") << "\n"
      << "set xlabel 'RMS position error over the window [m]'\nset ylabel 'draws'\n"
      << "top = " << top << "\nbin = top / 30.0\nset boxwidth bin\nset style fill solid 0.6\n"
      << "set xrange [0:top]\nset yrange [0:*]\n"
      << "set arrow from " << crit << ",graph 0 to " << crit << ",graph 1 nohead lw 2 lc rgb 'red'\n"
      << "plot " << data << " every ::1 using (floor(column(3)/bin)*bin + bin/2):(valid(3) ? 1 : 0) smooth frequency "
      << "with boxes lc rgb '#4a7ab5' title 'draws', NaN with lines lw 2 lc rgb 'red' title 'criterion'\n";
    if (report::run_gnuplot(s.str(), dir)) written.push_back(png);
  }
  const std::vector<std::string> varied = varied_parameters(results);
  for (const std::string& name : varied) {
    int column = 0;
    for (int i = 0; i < DrawParameters::kSize; ++i)
      if (name == DrawParameters::names()[static_cast<std::size_t>(i)]) column = 5 + i;
    const std::string png = prefix + "scatter_" + name + ".png";
    std::ostringstream s;
    s << gp_header(800, 520) << "set output " << report::gp_quote(png) << "\n"
      << "set title " << report::gp_quote(name + " against the worst RMS position error (failed draws as red crosses; "
                                                 "diverged ones at the top)") << "\n"
      << "set xlabel " << report::gp_quote(name) << "\nset ylabel 'RMS position error [m]'\n"
      << "set yrange [0:" << top << "]\n"
      << "set arrow from graph 0, first " << crit << " to graph 1, first " << crit << " nohead lc rgb 'red' dt 2\n"
      << "plot " << data << " every ::1 using " << column << ":(column(2) == 1 ? column(4) : NaN) with points pt 7 ps 0.5 "
      << "lc rgb '#4a7ab5' title 'passed', " << data << " every ::1 using " << column
      << ":(column(2) == 0 ? column(4) : NaN) with points pt 2 ps 1.2 lc rgb 'red' title 'failed'\n";
    if (report::run_gnuplot(s.str(), dir)) written.push_back(png);
  }
  return written;
}

}  // namespace rotorforge::verify
