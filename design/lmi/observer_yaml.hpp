// The spec's `observer:` block (YAML) -> ObserverProblem, and the table of its keys for the
// spec reference.
//
//   observer:
//     model: takeoff            # takeoff | takeoff-printed | custom
//     law: fast                 # adaptive (49) | fast (PI)
//     gamma: 10                 # or an r x r matrix
//     sigma: 5
//     objective: decay_rate     # feasibility | decay_rate | min_gain
//     decay_rate: 1.0
//     pole_region: {disk_center: -5, disk_radius: 5, sector_half_angle_deg: 45}
//
// A custom model gives A, B, C, E as lists of rows, e.g. E: [[0], [1]].
// Every error is an InputError naming the file, the 1-based line and the key
// ("observer.<key>"); an unknown key comes with the closest known one.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "design/lmi/builtin_models.hpp"
#include "design/lmi/observer_problem.hpp"

namespace rotorforge::observer {

struct SpecKey {
  std::string key;  // "gamma", "pole_region.disk_center", ...
  std::string type;
  std::string default_value;
  std::string unit;  // "-" when dimensionless
  std::string meaning;
};

// Every key of the observer block, in the order of the spec reference.
const std::vector<SpecKey>& observer_spec_keys();

// block may be null (all defaults: the take-off model with the default objective). The
// built-in take-off models take d_z/m from the caller: the spec's vehicle
// (takeoff_drag_over_mass), never a silent paper value (observer_problem_of in codegen).
ObserverProblem observer_problem_from_yaml(const YAML::Node& block, const std::string& file,
                                           double drag_over_mass = kTakeoffDragOverMass);

}  // namespace rotorforge::observer
