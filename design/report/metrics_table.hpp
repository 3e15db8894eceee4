// The Markdown metrics table of `compare` and of report.md.
#pragma once

#include <string>
#include <vector>

#include "design/sim/metrics.hpp"

namespace rotorforge::report {

std::string metrics_table(const std::vector<sim::Metrics>& rows);

}  // namespace rotorforge::report
