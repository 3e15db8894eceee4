#include "design/report/metrics_table.hpp"

#include <cstdio>

namespace rotorforge::report {

std::string metrics_table(const std::vector<sim::Metrics>& rows) {
  std::string out =
      "| scenario | controller | plant | RMS position error [m] | max position error [m] | RMS yaw error [rad] "
      "| final position error [m] | saturation fraction | diverged |\n"
      "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | --- |\n";
  char buf[512];
  for (const sim::Metrics& m : rows) {
    std::string div = m.divergence.diverged ? "yes, t = " : "no";
    if (m.divergence.diverged) {
      char t[32];
      std::snprintf(t, sizeof t, "%.3f s", m.divergence.time);
      div += t;
    }
    std::snprintf(buf, sizeof buf, "| %s | %s | %s | %.4g | %.4g | %.4g | %.4g | %.3f | %s |\n", m.scenario.c_str(),
                  m.controller.c_str(), m.plant.c_str(), m.rms_position_error, m.max_position_error,
                  m.rms_yaw_error, m.final_position_error, m.saturation_fraction, div.c_str());
    out += buf;
  }
  return out;
}

}  // namespace rotorforge::report
