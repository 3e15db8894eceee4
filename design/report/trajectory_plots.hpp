// Figures in the style of the paper's Figs. 3-8: per-axis tracking with the reference and
// both controllers, the 3-D path, and the control signals.
#pragma once

#include <string>
#include <vector>

namespace rotorforge::report {

struct TraceFile {
  std::string label;  // legend entry, e.g. "BSMC"
  std::string csv;    // file name of a trace.csv in the plot folder
};

// Writes <stem>_tracking.png, <stem>_path3d.png and <stem>_controls.png into dir from the
// given traces (the first trace's reference columns are drawn as the reference).
// Returns the file names written (empty when gnuplot is missing or failed).
std::vector<std::string> plot_trajectories(const std::string& dir, const std::string& stem,
                                           const std::string& title, const std::vector<TraceFile>& traces);

// f and f_hat (Figs. 9-10 style): <stem>_fault.png with the estimate and the error.
std::vector<std::string> plot_fault(const std::string& dir, const std::string& stem, const std::string& title,
                                    const std::vector<TraceFile>& traces);

}  // namespace rotorforge::report
