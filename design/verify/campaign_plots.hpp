// The figures of a campaign (gnuplot, PNG): the histogram of each draw's worst RMS position
// error with the criterion marked, and for every parameter the campaign varies, the
// parameter against that error with the failed draws marked. The numbers behind them are
// written as plots.csv beside them. Skipped with a warning when gnuplot is missing.
#pragma once

#include <string>
#include <vector>

#include "design/verify/campaign.hpp"

namespace rotorforge::verify {

// The parameters (draws.csv column names) that take more than one value over the results.
std::vector<std::string> varied_parameters(const std::vector<DrawResult>& results);

// Writes plots.csv and the PNGs into dir (file names prefixed with prefix); returns the PNG
// names written.
std::vector<std::string> plot_campaign(const std::string& dir, const std::vector<DrawResult>& results,
                                       const spec::VerificationSettings& v, const std::string& prefix = "");

}  // namespace rotorforge::verify
