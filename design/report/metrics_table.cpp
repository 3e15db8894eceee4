#include "design/report/metrics_table.hpp"

#include <cmath>
#include <cstdio>

namespace rotorforge::report {

std::string table_number(double v, const char* fmt) {
  if (!std::isfinite(v)) return "not measured";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::string metrics_table(const std::vector<sim::Metrics>& rows) {
  std::string out =
      "| scenario | controller | plant | RMS position error [m] | max position error [m] | RMS yaw error [rad] "
      "| final position error [m] | saturation fraction | diverged |\n"
      "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | --- |\n";
  std::vector<std::string> notes;
  for (const sim::Metrics& m : rows) {
    std::string div = m.divergence.diverged ? "yes, t = " : "no";
    if (m.divergence.diverged) {
      char t[32];
      std::snprintf(t, sizeof t, "%.3f s", m.divergence.time);
      div += t;
    }
    // A window that no control step reached has no errors: "not measured", never "nan".
    auto windowed = [&](double v) { return m.not_measured.empty() ? table_number(v, "%.4g") : "not measured"; };
    out += "| " + m.scenario + " | " + m.controller + " | " + m.plant + " | " + windowed(m.rms_position_error) + " | " +
           windowed(m.max_position_error) + " | " + windowed(m.rms_yaw_error) + " | " +
           table_number(m.final_position_error, "%.4g") + " | " + table_number(m.saturation_fraction, "%.3f") + " | " +
           div + " |\n";
    if (!m.not_measured.empty()) notes.push_back(m.scenario + " / " + m.controller + " / " + m.plant + ": " + m.not_measured);
  }
  if (!notes.empty()) {
    out += "\nNot measured:\n\n";
    for (const std::string& n : notes) out += "- " + n + "\n";
  }
  return out;
}

}  // namespace rotorforge::report
