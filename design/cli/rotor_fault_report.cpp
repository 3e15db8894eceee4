#include "design/cli/rotor_fault_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "design/report/number_text.hpp"

namespace rotorforge::cli {

namespace {

const sim::Metrics* intact_run(const std::vector<sim::Metrics>& rows, const sim::Metrics& m) {
  for (const sim::Metrics& r : rows)
    if (r.scenario == "paper-I" && r.controller == m.controller && r.plant == m.plant) return &r;
  return nullptr;
}

}  // namespace

std::string rotor_fault_section(const std::vector<sim::Metrics>& rows) {
  std::ostringstream o;
  bool any = false;
  for (const sim::Metrics& m : rows) {
    if (!m.input_faults.present) continue;
    if (!any) {
      o << "### All-rotor faults\n\nRotor 1 loses part of its thrust and drag torque at t = "
        << report::number_text(m.input_faults.onset, "%.4g", "-") << " s; the all-rotor fault observer (8 states, a fault on each of U1..U3 and "
           "on the vertical acceleration, design/lmi/rotor_fault_model.hpp) estimates them and the `-ftc` runs subtract "
           "the estimates. Settling: within 5 % of each channel's largest fault (`-`: the loss does not reach that "
           "channel); RMS position error over the window against paper-I's on the same law and plant. The observer's "
           "model is (9); on the rigid-body plant ((2b), (4)) the difference between the two is estimated as part of the "
           "fault, which on the channels the loss barely reaches (pitch, yaw) is more than 5 % of the rotor's own "
           "share, so those may not settle by that measure.\n\n"
           "| scenario | law | plant | RMS position error [m] | x intact | settling U1, U2, U3, thrust [s] | "
           "diverged |\n| --- | --- | --- | ---: | ---: | --- | --- |\n";
      any = true;
    }
    const sim::Metrics* intact = intact_run(rows, m);
    std::string st;
    for (double t : m.input_faults.settling_time) st += (st.empty() ? "" : ", ") + report::number_text(t, "%.3f", "-");
    const bool measured = m.not_measured.empty();
    o << "| " << m.scenario << " | " << m.controller << " | " << m.plant << " | "
      << (measured ? report::number_text(m.rms_position_error, "%.4g", "-") : "not measured") << " | "
      << (intact && measured && intact->not_measured.empty() ? report::number_text(m.rms_position_error / intact->rms_position_error, "%.2f", "-")
                                                             : "-")
      << " | " << st << " | " << (m.divergence.diverged ? "yes" : "no") << " |\n";
  }
  if (any) o << "\n";
  return o.str();
}

}  // namespace rotorforge::cli
