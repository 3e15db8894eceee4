// The observer selection in report.md (design/observer/observer_selection.hpp): the chosen
// Gamma and decay rate with both error figures (noise-free and with the spec's measurement
// noise), the grid's trade-off as a table, and a gnuplot figure of the estimation error
// against Gamma at the chosen decay rate (noise-free, noise alone, both), the chosen point
// marked.
#pragma once

#include <string>

#include "design/observer/observer_selection.hpp"

namespace rotorforge::cli {

// Writes observer_selection.csv (every candidate) and, with gnuplot, observer_selection.png
// into dir; returns the figure's file name, empty without gnuplot.
std::string plot_observer_selection(const std::string& dir, const observer::ObserverSelection& s);

std::string observer_selection_markdown(const observer::ObserverSelection& s, const std::string& plot);

// The all-rotor observer's per-channel Gamma (observer::select_channel_gammas): one row per
// fault channel, the chosen Gamma and its estimation errors with and without noise.
std::string rotor_gamma_markdown(const observer::ObserverSelection& s);

}  // namespace rotorforge::cli
