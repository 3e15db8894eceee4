#include "codegen/design_from_spec.hpp"

#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "codegen/fnv1a.hpp"
#include "codegen/gain_fields.hpp"
#include "design/common/version.hpp"
#include "design/spec/key_table.hpp"

namespace rotorforge::codegen {

std::vector<GainMetadata> gain_metadata_from_key_table() {
  std::vector<GainMetadata> out;
  for (const GainField& f : gain_fields()) {
    const spec::KeyInfo* k = spec::find_key(f.key_path());
    if (!k) throw std::logic_error("the key table has no entry " + f.key_path());
    GainMetadata m;
    const YAML::Node def = YAML::Load(k->default_yaml);
    if (def.IsSequence()) {
      for (const auto& e : def) m.default_value.push_back(e.as<double>());
    } else {
      m.default_value.push_back(def.as<double>());
    }
    if (static_cast<int>(m.default_value.size()) != f.size)
      throw std::logic_error("the key table's default of " + f.key_path() + " has the wrong size");
    m.min = k->min;
    m.max = k->max;
    m.min_exclusive = k->min_exclusive;
    m.unit = k->unit;
    m.meaning = k->meaning;
    out.push_back(m);
  }
  return out;
}

Design design_from_spec(const spec::Spec& s, const ControllerGains<double>& gains, AttitudeLaw law) {
  Design d;
  d.tool_version = kVersion;
  d.spec.file = s.file;
  d.spec.hash = fnv1a64(s.text);
  d.vehicle = s.vehicle;
  d.gains = gains;
  d.gain_metadata = gain_metadata_from_key_table();
  d.law = law;
  d.switching = s.controller.switching;
  d.control_filter = s.controller.control_filter;
  d.sample_period = s.controller.sample_period;
  d.max_rotor_speed = s.controller.max_rotor_speed;
  d.min_rotor_speed = s.controller.min_rotor_speed;
  d.desired_angle_raw = s.controller.desired_angle_raw;
  d.tilt_from_measured_yaw = s.controller.tilt_from_measured_yaw;
  d.thrust_scaling = s.controller.thrust_scaling;
  d.yaw_governor_acceleration = s.controller.yaw_governor_acceleration;
  d.yaw_governor_frequency = s.controller.yaw_governor_frequency;
  d.reference_ramp = s.controller.reference_ramp;
  d.integral_limit = s.controller.integral_limit;
  d.max_tilt = s.controller.max_tilt;
  d.min_vertical_acceleration = s.controller.min_vertical_acceleration;
  d.codegen.name_space = s.codegen.name_space;
  d.codegen.scalar = s.codegen.scalar;
  d.codegen.header = s.codegen.header;
  return d;
}

}  // namespace rotorforge::codegen
