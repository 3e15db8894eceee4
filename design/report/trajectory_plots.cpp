#include "design/report/trajectory_plots.hpp"

#include <sstream>

#include "design/report/gnuplot.hpp"

namespace rotorforge::report {

namespace {

// Columns of trace.csv (ARCHITECTURE.md), 1-based for gnuplot.
constexpr int kT = 1, kPsi = 6, kX = 8, kY = 10, kZ = 12, kXr = 14, kYr = 15, kZr = 16, kPsir = 17, kU1 = 18;
const char* kColors[] = {"#1f4fd8", "#2a9d3c", "#9b59b6", "#e67e22"};

std::string header(const std::string& png, int w, int h) {
  std::ostringstream s;
  s << "set terminal pngcairo size " << w << "," << h << " font 'Sans,10'\n"
    << "set output " << gp_quote(png) << "\nset datafile separator ','\nset key autotitle columnhead\n"
    << "set grid\n";
  return s.str();
}

}  // namespace

std::vector<std::string> plot_trajectories(const std::string& dir, const std::string& stem,
                                           const std::string& title, const std::vector<TraceFile>& traces) {
  if (traces.empty() || !gnuplot_available()) return {};
  std::vector<std::string> files;
  {
    const std::string png = stem + "_tracking.png";
    std::ostringstream s;
    s << header(png, 1100, 800) << "set multiplot layout 2,2 title " << gp_quote(title) << "\n";
    const int cols[4] = {kX, kY, kZ, kPsi};
    const int refs[4] = {kXr, kYr, kZr, kPsir};
    const char* names[4] = {"x [m]", "y [m]", "z [m]", "psi [rad]"};
    for (int a = 0; a < 4; ++a) {
      s << "set xlabel 't [s]'\nset ylabel '" << names[a] << "'\nplot " << gp_quote(traces[0].csv) << " using "
        << kT << ":" << refs[a] << " with lines lw 2 lc rgb '#d62728' title 'reference'";
      for (std::size_t i = 0; i < traces.size(); ++i)
        s << ", " << gp_quote(traces[i].csv) << " using " << kT << ":" << cols[a] << " with lines lw 1.5 lc rgb '"
          << kColors[i % 4] << "' title " << gp_quote(traces[i].label);
      s << "\n";
    }
    s << "unset multiplot\n";
    if (run_gnuplot(s.str(), dir)) files.push_back(png);
  }
  {
    const std::string png = stem + "_path3d.png";
    std::ostringstream s;
    s << header(png, 800, 700) << "set title " << gp_quote(title + ": 3-D path") << "\n"
      << "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset zlabel 'z [m]'\nset view 60,30\n"
      << "splot " << gp_quote(traces[0].csv) << " using " << kXr << ":" << kYr << ":" << kZr
      << " with lines lw 2 lc rgb '#d62728' title 'reference'";
    for (std::size_t i = 0; i < traces.size(); ++i)
      s << ", " << gp_quote(traces[i].csv) << " using " << kX << ":" << kY << ":" << kZ << " with lines lw 1.5 lc rgb '"
        << kColors[i % 4] << "' title " << gp_quote(traces[i].label);
    s << "\n";
    if (run_gnuplot(s.str(), dir)) files.push_back(png);
  }
  {
    const std::string png = stem + "_controls.png";
    std::ostringstream s;
    s << header(png, 1100, 800) << "set multiplot layout 2,2 title " << gp_quote(title + ": control signals") << "\n";
    const char* names[4] = {"U1 [rad/s^2]", "U2 [rad/s^2]", "U3 [rad/s^2]", "U4 [m/s^2]"};
    for (int a = 0; a < 4; ++a) {
      s << "set xlabel 't [s]'\nset ylabel '" << names[a] << "'\nplot ";
      for (std::size_t i = 0; i < traces.size(); ++i)
        s << (i ? ", " : "") << gp_quote(traces[i].csv) << " using " << kT << ":" << (kU1 + a)
          << " with lines lw 1 lc rgb '" << kColors[i % 4] << "' title " << gp_quote(traces[i].label);
      s << "\n";
    }
    s << "unset multiplot\n";
    if (run_gnuplot(s.str(), dir)) files.push_back(png);
  }
  return files;
}

std::vector<std::string> plot_fault(const std::string& dir, const std::string& stem, const std::string& title,
                                    const std::vector<TraceFile>& traces) {
  if (traces.empty() || !gnuplot_available()) return {};
  const std::string png = stem + "_fault.png";
  std::ostringstream s;
  // f and f_hat are the two columns after U4 (22 and 23).
  s << header(png, 1000, 700) << "set multiplot layout 2,1 title " << gp_quote(title) << "\n"
    << "set xlabel 't [s]'\nset ylabel 'fault [m/s^2]'\nplot " << gp_quote(traces[0].csv)
    << " using 1:22 with lines lw 2 lc rgb '#d62728' title 'f'";
  for (std::size_t i = 0; i < traces.size(); ++i)
    s << ", " << gp_quote(traces[i].csv) << " using 1:23 with lines lw 1.5 lc rgb '" << kColors[i % 4]
      << "' title " << gp_quote("f_hat " + traces[i].label);
  s << "\nset ylabel 'f - f_hat [m/s^2]'\nplot ";
  for (std::size_t i = 0; i < traces.size(); ++i)
    s << (i ? ", " : "") << gp_quote(traces[i].csv) << " using 1:($22-$23) with lines lw 1.5 lc rgb '"
      << kColors[i % 4] << "' title " << gp_quote(traces[i].label);
  s << "\nunset multiplot\n";
  if (run_gnuplot(s.str(), dir)) return {png};
  return {};
}

}  // namespace rotorforge::report
