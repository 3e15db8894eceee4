// The Markdown metrics table of `compare` and of report.md.
#pragma once

#include <string>
#include <vector>

#include "design/sim/metrics.hpp"

namespace rotorforge::report {

// One row per run; window errors of a run with Metrics::not_measured read "not measured",
// and the reasons follow the table.
std::string metrics_table(const std::vector<sim::Metrics>& rows);
// v printed with fmt, or "not measured" when it is not finite (no table prints "nan").
std::string table_number(double v, const char* fmt);

}  // namespace rotorforge::report
