// A loaded, validated spec: every value typed, defaults filled from the key table.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "design/model/plant.hpp"
#include "design/sim/scenario.hpp"
#include "design/spec/verification_settings.hpp"
#include "runtime/controller.hpp"

namespace rotorforge::spec {

struct SimulationSettings {
  double duration = 20.0;
  double step = 1e-3;
  model::State initial_state{};
  std::array<double, 2> window = {5.0, 20.0};
  double divergence_bound = 50.0;
  double transient = 2.0;
  double trace_period = 0.01;
  std::uint64_t seed = 1;
};

struct ControllerSettings {
  ControllerGains<double> gains{};
  Switching switching = Switching::kSaturation;
  bool control_filter = false;
  double sample_period = 1e-3;
  double max_rotor_speed = 0.0;  // vehicle.max_rotor_speed [rad/s]; 0: none
  double min_rotor_speed = 0.0;  // vehicle.min_rotor_speed [rad/s]
  double max_tilt = 1.2;
  double min_vertical_acceleration = 0.981;
  bool desired_angle_raw = true;
  bool tilt_from_measured_yaw = true;
  double yaw_governor_acceleration = 0.0;
  double yaw_governor_frequency = 1.0;
  double reference_ramp = 0.0;
  double integral_limit = 1.0;
  bool thrust_scaling = true;
};

struct TuningSettings {
  std::string global_algorithm, local_algorithm, aggregate, cost;
  long budget = 0;
  double global_fraction = 0;
  std::uint64_t seed = 1;
  int threads = 0;
  std::vector<std::string> scenarios;
  int monte_carlo = 0;
  std::vector<std::string> parameters;
  std::string tie_xy = "auto";  // auto | true | false
  std::string start = "rule";   // rule | spec
  double chattering_weight = 0, saturation_weight = 0, tilt_limit = 0, divergence_penalty = 0;
  double yaw_length = 0;  // [m]; 0: the vehicle's arm length
  // Per tunable gain name: [min, max] (from the table, or the spec's tuning.bounds).
  std::vector<std::pair<std::string, std::array<double, 2>>> bounds;
  bool ipopt = true;
  bool compare_laws = true;  // design tunes both attitude laws and ships the lower cost
  int ipopt_iterations = 0;
  double peak_tilt_limit = 0, peak_rotor_speed_limit = 0;
  // Line of the tuning block's keys, for errors found after loading (0: unknown).
  int line = 0;
};

struct CodegenSettings {
  std::string name_space = "rotorforge_generated";
  std::string scalar = "double";
  std::string header;  // file name; default <namespace>.hpp
};

struct Spec {
  std::string file;   // path, or "<built-in paper spec>"
  std::string text;   // the YAML source, for hashing
  VehicleParams<double> vehicle{};
  model::PlantModel plant = model::PlantModel::kDesign;
  bool ideal_actuators = false;  // plant.actuators: ideal | clipped
  bool motor_lag = false;        // plant.motor_lag resolved: fly vehicle.motor_time_constant
  std::string preset;            // vehicle.preset, "" when the spec gives every key
  SimulationSettings simulation;
  ControllerSettings controller;
  std::vector<sim::Scenario> scenarios;  // built-ins first, then the spec's (same name replaces)
  TuningSettings tuning;
  CodegenSettings codegen;
  VerificationSettings verification;  // the campaign of `rotorforge verify`
  YAML::Node observer;  // the raw `observer:` block (null when absent), for the observer layer
  int observer_line = 0;

  // The runtime configuration of the controller for a scenario.
  ControllerConfig<double> controller_config(AttitudeLaw law, bool control_filter) const noexcept;
};

// Parses and validates YAML text. `file` names it in errors. Throws InputError.
Spec load_spec_text(const std::string& text, const std::string& file);
// Reads a file (InputError when unreadable) or, for an empty path, the built-in paper spec.
Spec load_spec(const std::string& path);
// "" when the tuning work (budget x draws x steps of the tuning scenarios) is within
// limits::kMaxTuningSteps; else the reason, naming the limit.
std::string tuning_work_problem(const Spec& s);
// The built-in paper spec (examples/paper.yaml, embedded at build time).
const std::string& builtin_spec_text();
extern const char* const kBuiltinSpecName;

}  // namespace rotorforge::spec
