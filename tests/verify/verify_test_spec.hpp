// The built-in paper spec cut to short flights (3 s, window [1, 3] s) with a campaign block,
// so that a campaign of a few draws runs in a second or two.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rotorforge::testing {

inline std::string replace_once(std::string s, const std::string& from, const std::string& to) {
  const std::size_t p = s.find(from);
  if (p != std::string::npos) s.replace(p, from.size(), to);
  return s;
}

// verification: the YAML of the block's body (indented by two spaces).
inline std::string short_campaign_spec(const std::string& verification) {
  std::ifstream f(std::filesystem::path(ROTORFORGE_SOURCE_DIR) / "examples/paper.yaml", std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  std::string s = ss.str();
  s = replace_once(s, "  duration: 20.0", "  duration: 3.0");
  s = replace_once(s, "  window: [5.0, 20.0]", "  window: [1.0, 3.0]");
  return s + "\nverification:\n" + verification;
}

// A campaign that exercises every kind of distribution, wind, gusts and sensor noise.
inline const char* kMixedCampaign =
    "  draws: 6\n"
    "  seed: 7\n"
    "  scenarios: [paper-I, paper-II]\n"
    "  parameters:\n"
    "    mass: {distribution: uniform, min: 0.9, max: 1.1}\n"
    "    inertia_z: {distribution: truncated_normal, mean: 1.0, stddev: 0.2, min: 0.75, max: 1.45}\n"
    "    drag: {distribution: normal, mean: 1.0, stddev: 0.1}\n"
    "    rotor_effectiveness: {distribution: uniform, min: 0.95, max: 1.0}\n"
    "    wind_speed: {distribution: uniform, min: 0.0, max: 3.0}\n"
    "    gust_intensity: {distribution: fixed, value: 0.5}\n"
    "    initial_position: {distribution: normal, mean: 0.0, stddev: 0.05}\n"
    "    initial_attitude: {distribution: uniform, min: -0.02, max: 0.02}\n";

// Every drawn parameter at its nominal value, no sensor noise, and the motor lag `lag` (a
// distribution's YAML; empty: left out), so that a draw's plant differs from the spec's only by
// the lag.
inline std::string nominal_campaign(const std::string& lag, const std::string& scenarios = "[paper-I, paper-II]") {
  return "  draws: 2\n"
         "  seed: 5\n"
         "  scenarios: " + scenarios + "\n"
         "  parameters:\n"
         "    mass: {distribution: fixed, value: 1}\n"
         "    inertia_x: {distribution: fixed, value: 1}\n"
         "    inertia_y: {distribution: fixed, value: 1}\n"
         "    inertia_z: {distribution: fixed, value: 1}\n"
         "    drag: {distribution: fixed, value: 1}\n" +
         (lag.empty() ? std::string() : "    motor_time_constant: " + lag + "\n") +
         "  sensor_noise: {angle: 0, rate: 0, position: 0, velocity: 0}\n";
}

// The spec with its vehicle given its own rotor lag [s] (plant.motor_lag: auto then flies it).
inline std::string with_vehicle_lag(const std::string& spec, const std::string& seconds) {
  return replace_once(spec, "  min_rotor_speed: 0\n", "  min_rotor_speed: 0\n  motor_time_constant: " + seconds + "\n");
}

}  // namespace rotorforge::testing
