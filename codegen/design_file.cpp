#include "codegen/design_file.hpp"

#include "runtime/rotor_geometry.hpp"

#include <sstream>

#include "codegen/fnv1a.hpp"
#include "codegen/gain_fields.hpp"
#include "codegen/json_fields.hpp"
#include "codegen/names.hpp"
#include "codegen/observer_block.hpp"
#include "codegen/rotor_observer_block.hpp"
#include "design/common/text_checks.hpp"
#include "design/spec/key_table.hpp"

namespace rotorforge::codegen {

namespace {

Json list_or_number(const double* v, int n) {
  if (n == 1) return v[0];
  Json a = Json::array();
  for (int i = 0; i < n; ++i) a.push_back(v[i]);
  return a;
}

Json list(const double* v, int n) {
  Json a = Json::array();
  for (int i = 0; i < n; ++i) a.push_back(v[i]);
  return a;
}

// The key table's bounds for the spec key `key_path`, applied to a design.json field.
void check_bounds(const JsonFields& in, const std::string& key_path, double x, const std::string& field) {
  const spec::KeyInfo* k = spec::find_key(key_path);
  if (!k) return;
  const bool below = k->min_exclusive ? !(x > k->min) : !(x >= k->min);
  if (below || x > k->max) {
    std::ostringstream os;
    os << "value " << x << " is outside " << (k->min_exclusive ? "(" : "[") << k->min << ", " << k->max << "]";
    if (!k->unit.empty()) os << " " << k->unit;
    in.fail(field, os.str());
  }
}

double bounded_number(const JsonFields& in, const Json& obj, const std::string& key, const std::string& path,
                      const std::string& key_path) {
  const double x = in.number(obj, key, path);
  check_bounds(in, key_path, x, JsonFields::child(path, key));
  return x;
}

template <std::size_t N>
void bounded_numbers(const JsonFields& in, const Json& obj, const std::string& key, const std::string& path,
                     const std::string& key_path, double (&out)[N]) {
  const std::vector<double> v = in.numbers(obj, key, path, N);
  for (std::size_t i = 0; i < N; ++i) {
    check_bounds(in, key_path, v[i], JsonFields::element(JsonFields::child(path, key), i));
    out[i] = v[i];
  }
}

Json vehicle_json(const VehicleParams<double>& v) {
  Json j = Json::object();
  j["mass"] = v.mass;
  j["arm_length"] = v.arm_length;
  j["thrust_coefficient"] = v.thrust_coefficient;
  j["drag_torque_coefficient"] = v.drag_torque_coefficient;
  j["inertia"] = list(v.inertia, 3);
  j["rotor_inertia"] = v.rotor_inertia;
  j["rotational_drag"] = list(v.rotational_drag, 3);
  j["translational_drag"] = list(v.translational_drag, 3);
  j["gravity"] = v.gravity;
  Json rotors = Json::array();
  for (int i = 0; i < 4; ++i) {
    Json r = Json::object();
    r["position"] = list(v.rotor_position[i], 2);
    r["spin"] = v.rotor_spin[i] > 0 ? "ccw" : "cw";
    r["thrust_coefficient"] = v.rotor_thrust_coefficient[i];
    r["drag_torque_coefficient"] = v.rotor_drag_torque_coefficient[i];
    rotors.push_back(r);
  }
  j["rotors"] = rotors;
  j["motor_time_constant"] = v.motor_time_constant;
  j["thrust_curve"] = v.thrust_curve;
  return j;
}

VehicleParams<double> read_vehicle(const JsonFields& in, const Json& root) {
  const std::string P = "vehicle";
  const Json& j = in.object(root, P, "");
  in.only(j, {"mass", "arm_length", "thrust_coefficient", "drag_torque_coefficient", "inertia", "rotor_inertia",
              "rotational_drag", "translational_drag", "gravity", "rotors", "motor_time_constant", "thrust_curve"},
          P);
  VehicleParams<double> v{};
  v.mass = bounded_number(in, j, "mass", P, "vehicle.mass");
  v.arm_length = bounded_number(in, j, "arm_length", P, "vehicle.arm_length");
  v.thrust_coefficient = bounded_number(in, j, "thrust_coefficient", P, "vehicle.thrust_coefficient");
  v.drag_torque_coefficient = bounded_number(in, j, "drag_torque_coefficient", P, "vehicle.drag_torque_coefficient");
  bounded_numbers(in, j, "inertia", P, "vehicle.inertia", v.inertia);
  v.rotor_inertia = bounded_number(in, j, "rotor_inertia", P, "vehicle.rotor_inertia");
  bounded_numbers(in, j, "rotational_drag", P, "vehicle.rotational_drag", v.rotational_drag);
  bounded_numbers(in, j, "translational_drag", P, "vehicle.translational_drag", v.translational_drag);
  v.gravity = bounded_number(in, j, "gravity", P, "vehicle.gravity");
  const Json& rotors = in.field(j, "rotors", P);
  if (!rotors.is_array() || rotors.size() != 4) in.fail("vehicle.rotors", "expected a list of 4 rotors");
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string R = JsonFields::element("vehicle.rotors", i);
    const Json& r = rotors[i];
    if (!r.is_object()) in.fail(R, "expected an object");
    in.only(r, {"position", "spin", "thrust_coefficient", "drag_torque_coefficient"}, R);
    bounded_numbers(in, r, "position", R, "vehicle.rotors[].position", v.rotor_position[i]);
    const std::string spin = in.string(r, "spin", R);
    if (spin != "ccw" && spin != "cw") in.fail(R + ".spin", "expected ccw or cw, got `" + spin + "`");
    v.rotor_spin[i] = spin == "ccw" ? 1.0 : -1.0;
    v.rotor_thrust_coefficient[i] = bounded_number(in, r, "thrust_coefficient", R, "vehicle.rotors[].thrust_coefficient");
    v.rotor_drag_torque_coefficient[i] =
        bounded_number(in, r, "drag_torque_coefficient", R, "vehicle.rotors[].drag_torque_coefficient");
  }
  if (!rotor_effectiveness(v).valid)
    in.fail("vehicle.rotors", "this rotor layout cannot make every roll, pitch, yaw and thrust input");
  v.motor_time_constant = bounded_number(in, j, "motor_time_constant", P, "vehicle.motor_time_constant");
  v.thrust_curve = bounded_number(in, j, "thrust_curve", P, "vehicle.thrust_curve");
  return v;
}

Json gains_json(const Design& d) {
  Json j = Json::object();
  ControllerGains<double> g = d.gains;
  const auto& fields = gain_fields();
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const GainField& f = fields[i];
    const GainMetadata& m = d.gain_metadata.at(i);
    Json e = Json::object();
    e["value"] = list_or_number(f.values(g), f.size);
    e["default"] = list_or_number(m.default_value.data(), static_cast<int>(m.default_value.size()));
    e["min"] = m.min;
    e["max"] = m.max;
    e["min_exclusive"] = m.min_exclusive;
    e["unit"] = m.unit;
    e["meaning"] = m.meaning;
    j[f.name] = e;
  }
  return j;
}

// A gain's value or default: a number for a scalar gain, a list of `size` numbers otherwise.
std::vector<double> gain_numbers(const JsonFields& in, const Json& e, const std::string& key, const std::string& path,
                                 int size) {
  if (size == 1) return {in.number(e, key, path)};
  return in.numbers(e, key, path, static_cast<std::size_t>(size));
}

void read_gains(const JsonFields& in, const Json& controller, Design& d) {
  const std::string P = "controller.gains";
  const Json& j = in.object(controller, "gains", "controller");
  const auto& fields = gain_fields();
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool known = false;
    for (const GainField& f : fields) known = known || f.name == it.key();
    if (!known) in.fail(JsonFields::child(P, it.key()), "unknown gain");
  }
  d.gain_metadata.clear();
  for (const GainField& f : fields) {
    const std::string path = JsonFields::child(P, f.name);
    const Json& e = in.object(j, f.name, P);
    in.only(e, {"value", "default", "min", "max", "min_exclusive", "unit", "meaning"}, path);
    const std::vector<double> value = gain_numbers(in, e, "value", path, f.size);
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string field = f.size == 1 ? JsonFields::child(path, "value")
                                            : JsonFields::element(JsonFields::child(path, "value"), i);
      check_bounds(in, f.key_path(), value[i], field);
      f.values(d.gains)[i] = value[i];
    }
    GainMetadata m;
    m.default_value = gain_numbers(in, e, "default", path, f.size);
    m.min = in.number(e, "min", path);
    m.max = in.number(e, "max", path);
    m.min_exclusive = in.boolean(e, "min_exclusive", path);
    m.unit = in.string(e, "unit", path);
    m.meaning = in.string(e, "meaning", path);
    d.gain_metadata.push_back(m);
  }
}

Json controller_json(const Design& d) {
  Json j = Json::object();
  j["law"] = law_name(d.law);
  j["switching"] = switching_name(d.switching);
  j["control_filter"] = d.control_filter;
  j["sample_period"] = d.sample_period;
  Json limits = Json::object();
  limits["max_rotor_speed"] = d.max_rotor_speed;
  limits["min_rotor_speed"] = d.min_rotor_speed;
  limits["max_tilt"] = d.max_tilt;
  limits["min_vertical_acceleration"] = d.min_vertical_acceleration;
  j["limits"] = limits;
  j["desired_angle"] = d.desired_angle_raw ? "raw" : "filtered";
  j["tilt_yaw"] = d.tilt_from_measured_yaw ? "measured" : "reference";
  j["yaw_governor"] = Json{{"acceleration", d.yaw_governor_acceleration}, {"frequency", d.yaw_governor_frequency}};
  j["reference_ramp"] = d.reference_ramp;
  j["integral_limit"] = d.integral_limit;
  j["thrust_scaling"] = d.thrust_scaling;
  j["gains"] = gains_json(d);
  return j;
}

void read_controller(const JsonFields& in, const Json& root, Design& d) {
  const std::string P = "controller";
  const Json& j = in.object(root, P, "");
  in.only(j, {"law", "switching", "control_filter", "sample_period", "limits", "desired_angle", "tilt_yaw", "yaw_governor", "reference_ramp",
              "integral_limit", "thrust_scaling", "gains"},
          P);
  const std::string law = in.string(j, "law", P);
  if (!parse_law(law, d.law))
    in.fail("controller.law", "expected sliding_mode or backstepping, got `" + law + "`");
  const std::string sw = in.string(j, "switching", P);
  if (!parse_switching(sw, d.switching))
    in.fail("controller.switching", "expected sign, saturation or tanh, got `" + sw + "`");
  d.control_filter = in.boolean(j, "control_filter", P);
  d.sample_period = bounded_number(in, j, "sample_period", P, "controller.sample_period");
  const std::string L = "controller.limits";
  const Json& limits = in.object(j, "limits", P);
  in.only(limits, {"max_rotor_speed", "min_rotor_speed", "max_tilt", "min_vertical_acceleration"}, L);
  d.max_rotor_speed = bounded_number(in, limits, "max_rotor_speed", L, "vehicle.max_rotor_speed");
  d.min_rotor_speed = bounded_number(in, limits, "min_rotor_speed", L, "vehicle.min_rotor_speed");
  const std::string angle = in.string(j, "desired_angle", P);
  if (angle != "raw" && angle != "filtered")
    in.fail("controller.desired_angle", "expected raw or filtered, got `" + angle + "`");
  d.desired_angle_raw = angle == "raw";
  const std::string tilt = in.string(j, "tilt_yaw", P);
  if (tilt != "measured" && tilt != "reference")
    in.fail("controller.tilt_yaw", "expected measured or reference, got `" + tilt + "`");
  d.tilt_from_measured_yaw = tilt == "measured";
  const Json& gov = in.object(j, "yaw_governor", P);
  in.only(gov, {"acceleration", "frequency"}, "controller.yaw_governor");
  d.yaw_governor_acceleration = bounded_number(in, gov, "acceleration", "controller.yaw_governor", "controller.yaw_governor.acceleration");
  d.yaw_governor_frequency = bounded_number(in, gov, "frequency", "controller.yaw_governor", "controller.yaw_governor.frequency");
  d.reference_ramp = bounded_number(in, j, "reference_ramp", P, "controller.reference_ramp");
  d.integral_limit = bounded_number(in, j, "integral_limit", P, "controller.integral_limit");
  d.thrust_scaling = in.boolean(j, "thrust_scaling", P);
  d.max_tilt = bounded_number(in, limits, "max_tilt", L, "controller.max_tilt");
  d.min_vertical_acceleration =
      bounded_number(in, limits, "min_vertical_acceleration", L, "controller.min_vertical_acceleration");
  read_gains(in, j, d);
}

}  // namespace

std::string write_design_json(const Design& d) {
  Json j = Json::object();
  j["format"] = kDesignFormat;
  j["format_version"] = kDesignFormatVersion;
  j["tool_version"] = d.tool_version;
  Json hash = Json::object();
  hash["algorithm"] = kSpecHashAlgorithm;
  hash["value"] = hash_hex(d.spec.hash);
  Json spec = Json::object();
  spec["file"] = d.spec.file;
  spec["hash"] = hash;
  j["spec"] = spec;
  j["vehicle"] = vehicle_json(d.vehicle);
  j["controller"] = controller_json(d);
  if (d.observer) j["observer"] = observer_to_json(*d.observer);
  if (d.rotor_observer) j["rotor_observer"] = rotor_observer_to_json(*d.rotor_observer);
  Json cg = Json::object();
  cg["namespace"] = d.codegen.name_space;
  cg["scalar"] = d.codegen.scalar;
  cg["header"] = d.codegen.header;
  j["codegen"] = cg;
  return j.dump(2) + "\n";
}

Design read_design_json(const std::string& text, const std::string& file) {
  const JsonFields in(file);
  const Json root = in.parse(text);
  if (!root.is_object()) in.fail("(document)", "a design.json is a JSON object");
  in.only(root, {"format", "format_version", "tool_version", "spec", "vehicle", "controller", "observer", "rotor_observer",
                 "codegen"},
          "");
  if (in.string(root, "format", "") != kDesignFormat)
    in.fail("format", std::string("expected \"") + kDesignFormat + "\"; this is not a rotorforge design");
  if (in.integer(root, "format_version", "") != kDesignFormatVersion)
    in.fail("format_version", "unsupported version; this tool reads version " + std::to_string(kDesignFormatVersion));

  Design d;
  d.tool_version = in.string(root, "tool_version", "");
  // It is printed in a // comment of the header: a line break (or a trailing backslash,
  // which splices the next line into the comment) would put text into the code.
  if (const std::string p = name_problem(d.tool_version); !p.empty()) in.fail("tool_version", p);
  const Json& spec = in.object(root, "spec", "");
  in.only(spec, {"file", "hash"}, "spec");
  d.spec.file = in.string(spec, "file", "spec");
  const Json& hash = in.object(spec, "hash", "spec");
  in.only(hash, {"algorithm", "value"}, "spec.hash");
  if (in.string(hash, "algorithm", "spec.hash") != kSpecHashAlgorithm)
    in.fail("spec.hash.algorithm", std::string("expected \"") + kSpecHashAlgorithm + "\"");
  if (!parse_hash_hex(in.string(hash, "value", "spec.hash"), d.spec.hash))
    in.fail("spec.hash.value", "expected 16 lower-case hexadecimal digits");

  d.vehicle = read_vehicle(in, root);
  read_controller(in, root, d);
  if (root.contains("observer")) d.observer = observer_from_json(in.object(root, "observer", ""), in, "observer");
  if (root.contains("rotor_observer")) {
    d.rotor_observer = rotor_observer_from_json(in.object(root, "rotor_observer", ""), in, "rotor_observer");
    // The header runs the observer at the controller's period: one period for both.
    if (d.rotor_observer->sample_period != d.sample_period)
      in.fail("rotor_observer.sample_period", "differs from controller.sample_period");
  }

  const Json& cg = in.object(root, "codegen", "");
  in.only(cg, {"namespace", "scalar", "header"}, "codegen");
  d.codegen.name_space = in.string(cg, "namespace", "codegen");
  d.codegen.scalar = in.string(cg, "scalar", "codegen");
  d.codegen.header = in.string(cg, "header", "codegen");
  if (const std::string p = namespace_problem(d.codegen.name_space); !p.empty()) in.fail("codegen.namespace", p);
  if (const std::string p = scalar_problem(d.codegen.scalar); !p.empty()) in.fail("codegen.scalar", p);
  if (const std::string p = header_name_problem(d.codegen.header); !p.empty()) in.fail("codegen.header", p);
  return d;
}

bool looks_like_design_json(const std::string& text) noexcept {
  for (char c : text) {
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') continue;
    return c == '{';
  }
  return false;
}

}  // namespace rotorforge::codegen
