#include "design/sim/metrics_json.hpp"

#include <cmath>

namespace rotorforge::sim {

namespace {
// JSON has no NaN: a quantity that does not exist (a fault step that never settled) is null.
nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }
}  // namespace

nlohmann::json to_json(const Metrics& m) {
  nlohmann::json j;
  j["scenario"] = m.scenario;
  j["controller"] = m.controller;
  j["plant"] = m.plant;
  j["window"] = {m.window[0], m.window[1]};
  j["measured"] = m.not_measured.empty();
  if (!m.not_measured.empty()) j["not_measured"] = m.not_measured;
  j["rms_position_error"] = number_or_null(m.rms_position_error);
  j["max_position_error"] = number_or_null(m.max_position_error);
  j["rms_yaw_error"] = number_or_null(m.rms_yaw_error);
  j["rms_yaw_target_error"] = number_or_null(m.rms_yaw_target_error);
  j["final_position_error"] = number_or_null(m.final_position_error);
  j["rms_altitude_error"] = number_or_null(m.rms_altitude_error);
  j["integral_squared_error"] = number_or_null(m.integral_squared_error);
  j["itae"] = number_or_null(m.itae);
  j["total_variation"] = {m.total_variation[0], m.total_variation[1], m.total_variation[2], m.total_variation[3]};
  j["saturation_fraction"] = m.saturation_fraction;
  j["saturation_fraction_window"] = number_or_null(m.saturation_fraction_window);
  j["saturation_fraction_after_transient"] = m.saturation_fraction_after_transient;
  j["last_saturation_time"] = number_or_null(m.last_saturation_time);
  j["attitude_clamp_fraction"] = m.clamp_fraction;
  j["nonfinite_input_fraction"] = m.nonfinite_input_fraction;
  j["singular_attitude_fraction"] = m.singular_attitude_fraction;
  j["max_tilt"] = number_or_null(m.max_tilt);
  j["max_rotor_speed"] = m.max_rotor_speed;
  j["min_rotor_speed"] = m.min_rotor_speed;
  j["rotor_speed_range"] = {m.min_rotor_speed, m.max_rotor_speed};
  j["control_steps"] = m.control_steps;
  j["diverged"] = m.divergence.diverged;
  if (m.divergence.diverged) {
    nlohmann::json d;
    d["time"] = m.divergence.time;
    d["reason"] = m.divergence.reason;
    nlohmann::json st = nlohmann::json::array();
    for (double v : m.divergence.state) st.push_back(number_or_null(v));
    d["state"] = st;
    j["divergence"] = d;
  }
  if (m.has_fault_estimate) {
    j["fault_rms_error"] = number_or_null(m.fault_rms_error);
    j["fault_max_error"] = number_or_null(m.fault_max_error);
    j["fault_error_from"] = m.fault_error_from;
    nlohmann::json st = nlohmann::json::array();
    for (double v : m.fault_settling_times) st.push_back(number_or_null(v));
    j["fault_settling_times"] = st;
  }
  if (m.input_faults.present) {
    // The all-rotor observer's figures per channel (U1, U2, U3, vertical acceleration).
    const InputFaultMetrics& f = m.input_faults;
    auto list = [&](const std::array<double, 4>& v) {
      nlohmann::json a = nlohmann::json::array();
      for (double x : v) a.push_back(number_or_null(x));
      return a;
    };
    j["input_faults"] = {{"onset", f.onset},
                         {"max_fault", list(f.max_fault)},
                         {"settling_times", list(f.settling_time)},
                         {"rms_errors", list(f.rms_error)}};
  }
  return j;
}

}  // namespace rotorforge::sim
