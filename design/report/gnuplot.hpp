// Plots through gnuplot (PNG). When gnuplot is missing, plotting is skipped with a warning:
// the numbers (CSV, Markdown) are written either way.
#pragma once

#include <string>

namespace rotorforge::report {

bool gnuplot_available();
// Runs a gnuplot script in `workdir`; returns false (and prints the reason to stderr) on failure.
bool run_gnuplot(const std::string& script, const std::string& workdir);

// Quotes a path or text for a gnuplot string literal.
std::string gp_quote(const std::string& s);

}  // namespace rotorforge::report
