// Loading a spec: parse the YAML, check every key against the key table (unknown keys get
// a "did you mean"), check every value's type and bounds, then build the typed Spec with
// the table's defaults for what is missing. Errors name the file, the line and the key.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <fstream>
#include <sstream>

#include "design/common/bounded_read.hpp"
#include "design/common/errors.hpp"
#include "design/common/limits.hpp"
#include "design/common/setting_names.hpp"
#include "design/common/text_checks.hpp"
#include "design/spec/key_table.hpp"
#include "design/spec/reference_loader.hpp"
#include "design/spec/single_document.hpp"
#include "design/spec/spec.hpp"
#include "design/spec/vehicle_plausibility.hpp"
#include "design/spec/vehicle_presets.hpp"
#include "design/spec/verification_loader.hpp"
#include "design/model/authority.hpp"
#include "runtime/rotor_geometry.hpp"

namespace rotorforge::spec {

namespace {

int line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

// yaml-cpp keeps every entry of a map with a repeated key and lookups find the first, so a
// repeated key would silently lose its second value: refuse it, anywhere in the tree (the
// observer block included), naming both lines.
void check_duplicate_keys(const YAML::Node& n, const std::string& path, const std::string& file) {
  if (n.IsSequence()) {
    for (const auto& e : n) check_duplicate_keys(e, path + "[]", file);
  } else if (n.IsMap()) {
    std::map<std::string, int> seen;
    for (const auto& kv : n) {
      if (kv.first.IsScalar()) {
        const std::string key = kv.first.Scalar();
        const std::string where = path.empty() ? key : path + "." + key;
        const auto [it, fresh] = seen.emplace(key, line_of(kv.first));
        if (!fresh)
          throw InputError(file, line_of(kv.first), where,
                           "duplicate key `" + key + "` (first given at line " + std::to_string(it->second) +
                               "); give each key once");
        check_duplicate_keys(kv.second, where, file);
      }
    }
  }
}

// Every scenario's integration steps, the sum over the spec and the trace rows, before any
// run allocates or loops (design/common/limits.hpp). Divisions, not products, so that no
// intermediate overflows.
void check_work_limits(const YAML::Node& root, const std::vector<sim::Scenario>& scenarios,
                       const SimulationSettings& sim, double sample_period, const std::string& file) {
  const YAML::Node list = root["scenarios"];
  auto node_of = [&](const std::string& name, const char* key) -> std::pair<YAML::Node, std::string> {
    if (list && list.IsSequence())
      for (const auto& item : list)
        if (item["name"] && item["name"].Scalar() == name && item[key]) return {item[key], std::string("scenarios[].") + key};
    YAML::Node n = root["simulation"] ? root["simulation"]["step"] : YAML::Node();
    return {n ? n : root, "simulation.step"};
  };
  auto text = [](double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", x);
    return std::string(b);
  };
  double total = 0;
  const double per_row = std::max(sim.trace_period, sample_period);
  for (const sim::Scenario& sc : scenarios) {
    const double steps = sc.duration / sim.step;
    if (!(steps <= limits::kMaxStepsPerRun)) {
      const auto [n, field] = node_of(sc.name, "duration");
      throw InputError(file, line_of(n), field,
                       "scenario `" + sc.name + "` needs " + text(steps) + " integration steps (duration " +
                           text(sc.duration) + " s / simulation.step " + text(sim.step) +
                           " s), more than the limit kMaxStepsPerRun = " + text(limits::kMaxStepsPerRun));
    }
    total += steps;
    if (per_row > 0 && !(sc.duration / per_row <= limits::kMaxTraceRows)) {
      YAML::Node n = root["simulation"] ? root["simulation"]["trace_period"] : YAML::Node();
      throw InputError(file, line_of(n ? n : root), "simulation.trace_period",
                       "scenario `" + sc.name + "` would write " + text(sc.duration / per_row) +
                           " trace rows, more than the limit kMaxTraceRows = " + text(limits::kMaxTraceRows) +
                           "; choose a longer trace_period");
    }
  }
  if (!(total <= limits::kMaxStepsPerSpec)) {
    const YAML::Node n = list ? list : root;
    throw InputError(file, line_of(n), list ? "scenarios" : "simulation.step",
                     "the scenarios need " + text(total) + " integration steps in all, more than the limit "
                     "kMaxStepsPerSpec = " + text(limits::kMaxStepsPerSpec));
  }
}

class Loader {
 public:
  Loader(const YAML::Node& root, std::string file) : root_(root), file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& n, const std::string& path, const std::string& what) const {
    throw InputError(file_, line_of(n), path, what);
  }

  // --- validation -------------------------------------------------------------------------
  void validate_map(const YAML::Node& map, const std::string& block) const {
    if (!map.IsMap()) fail(map, block.empty() ? "(top level)" : block, "expected a block of keys");
    for (const auto& kv : map) {
      if (!kv.first.IsScalar()) fail(kv.first, block.empty() ? "(top level)" : block, "a key must be a plain name");
      const std::string key = kv.first.Scalar();
      const std::string table_path = block.empty() ? key : block + "." + key;
      // Keys are nested blocks (`vehicle:` then `mass:`), never dotted paths; only the gain
      // names under tuning.bounds contain a dot (`command_filter.frequency`), as in
      // tuning.parameters.
      if ((key.find('.') != std::string::npos && block != "tuning.bounds") || key.find('[') != std::string::npos)
        fail(kv.first, display(table_path),
             "unknown key `" + key + "`; write nested blocks (`a:` then `  b:`), not dotted paths");
      const KeyInfo* info = find_key(table_path);
      if (!info) {
        std::string msg = "unknown key `" + key + "`";
        const std::string s = suggest(key, child_keys(block));
        if (!s.empty()) msg += "; did you mean `" + s + "`?";
        fail(kv.first, display(table_path), msg);
      }
      validate_value(kv.second, *info);
    }
  }

  void validate_value(const YAML::Node& v, const KeyInfo& k) const {
    const std::string path = display(k.path);
    switch (k.type) {
      case KeyType::kBlock:
        validate_map(v, k.path);
        break;
      case KeyType::kOpaque:
        if (!v.IsMap()) fail(v, path, "expected a block of keys");
        break;
      case KeyType::kList:
        if (!v.IsSequence()) fail(v, path, "expected a list of blocks (`- name: ...`)");
        for (const auto& item : v) {
          validate_map(item, k.path + "[]");
          if (k.path == "scenarios" && !item["name"]) fail(item, path + "[].name", "every scenario needs a `name`");
        }
        break;
      case KeyType::kNumber:
      case KeyType::kInteger:
        check_number(v, k, path);
        break;
      case KeyType::kBool:
        if (!v.IsScalar()) fail(v, path, "expected true or false");
        try {
          (void)v.as<bool>();
        } catch (const YAML::Exception&) {
          fail(v, path, "expected true or false, got `" + v.Scalar() + "`");
        }
        break;
      case KeyType::kString:
        if (!v.IsScalar()) fail(v, path, "expected a name");
        check_choice(v, k, path);
        break;
      case KeyType::kNumberList:
        if (!v.IsSequence()) fail(v, path, "expected a list of numbers like [1, 2, 3]");
        if (k.size > 0 && static_cast<int>(v.size()) != k.size)
          fail(v, path, "expected " + std::to_string(k.size) + " numbers, got " + std::to_string(v.size()));
        for (const auto& e : v) check_number(e, k, path);
        break;
      case KeyType::kNumberRows:
        if (!v.IsSequence()) fail(v, path, "expected a list of rows like [[0, 0, 0, 1, 0], [4, 1, 0, 1, 0]]");
        for (const auto& r : v) {
          if (!r.IsSequence()) fail(r, path, "expected a row of numbers like [0, 0, 0, 1, 0]");
          if (k.size > 0 && static_cast<int>(r.size()) != k.size)
            fail(r, path, "expected rows of " + std::to_string(k.size) + " numbers, got " + std::to_string(r.size()));
          for (const auto& e : r) check_number(e, k, path);
        }
        break;
      case KeyType::kStringList:
        if (!v.IsSequence()) fail(v, path, "expected a list of names like [a, b]");
        for (const auto& e : v) {
          if (!e.IsScalar()) fail(e, path, "expected a name");
          check_choice(e, k, path);
        }
        break;
    }
  }

  void check_choice(const YAML::Node& v, const KeyInfo& k, const std::string& path) const {
    if (k.choices.empty()) return;
    std::vector<std::string> options;
    std::stringstream ss(k.choices);
    for (std::string o; std::getline(ss, o, '|');) options.push_back(o);
    for (const auto& o : options)
      if (o == v.Scalar()) return;
    std::string msg = "`" + v.Scalar() + "` is not one of " + k.choices;
    const std::string s = suggest(v.Scalar(), options);
    if (!s.empty()) msg += "; did you mean `" + s + "`?";
    fail(v, path, msg);
  }

  void check_number(const YAML::Node& v, const KeyInfo& k, const std::string& path) const {
    if (!v.IsScalar()) fail(v, path, "expected a number");
    double x;
    try {
      x = v.as<double>();
    } catch (const YAML::Exception&) {
      fail(v, path, "expected a number, got `" + v.Scalar() + "`");
    }
    if (!std::isfinite(x)) fail(v, path, "expected a finite number, got `" + v.Scalar() + "`");
    if (k.type == KeyType::kInteger && x != std::floor(x)) fail(v, path, "expected a whole number, got `" + v.Scalar() + "`");
    const std::string why = bounds_violation(k, x, v.Scalar());
    if (!why.empty()) fail(v, path, why);
  }

  // "scenarios[].noise.power" -> "scenarios[i].noise.power" is resolved by the caller;
  // the table path reads well enough in messages.
  static std::string display(const std::string& p) { return p; }

  // --- typed access with the table's defaults -----------------------------------------------
  YAML::Node lookup(const YAML::Node& base, const std::string& rel) const {
    // Node::reset re-points the handle; plain assignment would overwrite the node's content.
    YAML::Node n;
    n.reset(base);
    std::stringstream ss(rel);
    for (std::string part; std::getline(ss, part, '.');) {
      if (!n || !n.IsMap()) return YAML::Node();
      const YAML::Node child = n[part];
      n.reset(child);
    }
    return n;
  }
  YAML::Node value_or_default(const YAML::Node& base, const std::string& table_path, const std::string& rel) const {
    YAML::Node n = lookup(base, rel);
    if (n && !n.IsNull()) return n;
    const KeyInfo* k = find_key(table_path);
    return YAML::Load(k ? k->default_yaml : std::string());
  }
  double number(const std::string& path) const { return value_or_default(root_, path, path).as<double>(); }
  std::string text(const std::string& path) const {
    const YAML::Node n = value_or_default(root_, path, path);
    return n.IsNull() ? std::string() : n.as<std::string>();
  }
  bool flag(const std::string& path) const { return value_or_default(root_, path, path).as<bool>(); }
  template <std::size_t N>
  void numbers(const std::string& path, double (&out)[N]) const {
    const YAML::Node n = value_or_default(root_, path, path);
    for (std::size_t i = 0; i < N; ++i) out[i] = n[i].as<double>();
  }
  std::vector<std::string> names(const std::string& path) const {
    std::vector<std::string> out;
    for (const auto& e : value_or_default(root_, path, path)) out.push_back(e.as<std::string>());
    return out;
  }

  const YAML::Node& root() const { return root_; }
  const std::string& file() const { return file_; }

 private:
  YAML::Node root_;
  std::string file_;
};

void build_scenario(const Loader& L, const YAML::Node& item, const Spec& spec, sim::Scenario& s) {
  const std::string P = "scenarios[].";
  auto has = [&](const std::string& rel) { YAML::Node n = L.lookup(item, rel); return n && !n.IsNull(); };
  auto num = [&](const std::string& rel) { return L.lookup(item, rel).as<double>(); };
  s.name = item["name"].as<std::string>();
  if (const std::string p = name_problem(s.name); !p.empty()) L.fail(item["name"], P + "name", p);
  if (has("description")) {
    s.description = item["description"].as<std::string>();
    if (const std::string p = text_problem(s.description); !p.empty()) L.fail(item["description"], P + "description", p);
  }
  if (has("duration")) s.duration = num("duration");
  if (has("initial_state"))
    for (int i = 0; i < kStateSize; ++i) s.initial_state[i] = item["initial_state"][i].as<double>();
  if (has("reference")) build_reference(L.lookup(item, "reference"), L.file(), s.reference);
  if (has("inertia_scale"))
    for (int i = 0; i < 3; ++i) s.inertia_scale[i] = item["inertia_scale"][i].as<double>();
  if (has("mass_scale")) s.mass_scale = num("mass_scale");
  if (has("drag_scale")) s.drag_scale = num("drag_scale");
  if (has("noise.enabled")) s.noise.enabled = L.lookup(item, "noise.enabled").as<bool>();
  if (has("noise.power")) s.noise.power = num("noise.power");
  if (has("noise.sample_time")) s.noise.sample_time = num("noise.sample_time");
  if (has("noise.clip")) s.noise.clip = num("noise.clip");
  if (has("noise.seed")) s.noise.seed = static_cast<std::uint64_t>(num("noise.seed"));
  else if (!has("base")) s.noise.seed = spec.simulation.seed;
  if (has("noise.channels")) {
    static const char* kCh[6] = {"phi", "theta", "psi", "x", "y", "z"};
    s.noise.channels = {false, false, false, false, false, false};
    for (const auto& c : L.lookup(item, "noise.channels"))
      for (int i = 0; i < 6; ++i)
        if (c.as<std::string>() == kCh[i]) s.noise.channels[i] = true;
  }
  if (has("fault.type")) sim::parse_fault_kind(L.lookup(item, "fault.type").as<std::string>(), s.fault.kind);
  if (has("fault.times")) s.fault.times = L.lookup(item, "fault.times").as<std::vector<double>>();
  if (has("fault.levels")) s.fault.levels = L.lookup(item, "fault.levels").as<std::vector<double>>();
  if (has("fault.amplitude")) s.fault.amplitude = num("fault.amplitude");
  if (has("fault.frequency")) s.fault.frequency = num("fault.frequency");
  if (has("control_filter")) s.control_filter = item["control_filter"].as<bool>();
  if (has("fault_compensation")) s.fault_compensation = item["fault_compensation"].as<bool>();
  if (has("observer_noise")) s.observer_noise = item["observer_noise"].as<bool>();

  // Consistency the table cannot express.
  if (s.fault.kind == sim::FaultSpec::Kind::kSteps) {
    if (s.fault.times.size() != s.fault.levels.size() || s.fault.times.empty())
      L.fail(item["fault"], P + "fault.levels", "`times` and `levels` must have the same, non-zero length");
    for (std::size_t i = 1; i < s.fault.times.size(); ++i)
      if (!(s.fault.times[i] > s.fault.times[i - 1]))
        L.fail(item["fault"], P + "fault.times", "times must increase strictly");
  }
  if (s.noise.enabled && s.noise.sample_time < spec.simulation.step)
    L.fail(item, P + "noise.sample_time", "must be at least simulation.step");
}

// vehicle.frame, or the four entries of vehicle.rotors, into the rotor layout; the layout
// must make every U (rotor_geometry.hpp), or no allocation exists.
void load_rotors(const Loader& L, const YAML::Node& root, VehicleParams<double>& v) {
  v = with_frame(v, L.text("vehicle.frame") == "x" ? Frame::kX : Frame::kPlus);
  const YAML::Node rotors = L.lookup(root, "vehicle.rotors");
  const bool given = rotors.IsSequence();  // lookup() gives a null node for a missing key
  if (given) {
    if (L.lookup(root, "vehicle.frame").IsScalar())
      L.fail(rotors, "vehicle.rotors", "give either vehicle.frame or vehicle.rotors, not both");
    if (rotors.size() != 4)
      L.fail(rotors, "vehicle.rotors", "expected 4 rotors, got " + std::to_string(rotors.size()));
    for (std::size_t i = 0; i < 4; ++i) {
      const YAML::Node r = rotors[i];
      const std::string P = "vehicle.rotors[" + std::to_string(i) + "]";
      if (!r["position"]) L.fail(r, P + ".position", "every rotor needs a position [x, y]");
      if (!r["spin"]) L.fail(r, P + ".spin", "every rotor needs a spin (ccw or cw)");
      v.rotor_position[i][0] = r["position"][0].as<double>();
      v.rotor_position[i][1] = r["position"][1].as<double>();
      v.rotor_spin[i] = r["spin"].as<std::string>() == "ccw" ? 1.0 : -1.0;
      if (r["thrust_coefficient"]) v.rotor_thrust_coefficient[i] = r["thrust_coefficient"].as<double>();
      if (r["drag_torque_coefficient"]) v.rotor_drag_torque_coefficient[i] = r["drag_torque_coefficient"].as<double>();
    }
  }
  if (!rotor_effectiveness(v).valid)
    L.fail(given ? rotors : root, given ? "vehicle.rotors" : "vehicle.frame",
           "this rotor layout cannot make every roll, pitch, yaw and thrust input (its effectiveness matrix is "
           "singular, or a rotor does not add thrust with the collective): check the positions and spins");
}

// No silent vehicle: the spec's vehicle block, completed from its preset (keys given beside
// the preset win), must have every physical key (vehicle_presets.hpp). The block is
// completed in place, so the typed reads below see the preset's values.
struct CompletedVehicle {
  std::string preset;                    // "" when none
  std::vector<std::string> from_preset;  // keys the preset filled
};

CompletedVehicle complete_vehicle(const Loader& L, YAML::Node& root) {
  CompletedVehicle out;
  const std::string presets = vehicle_preset_names();
  YAML::Node vehicle = root["vehicle"];
  if (!vehicle || vehicle.IsNull())
    L.fail(root, "vehicle",
           "missing: a spec describes the vehicle it is designed for, either every physical key or a preset "
           "(`vehicle: {preset: NAME}`, NAME one of " + presets + "; docs/vehicles.md)");
  if (const YAML::Node p = vehicle["preset"]) {
    out.preset = p.Scalar();
    const VehiclePreset* preset = find_vehicle_preset(out.preset);  // the table checked the name
    const YAML::Node values = YAML::Load(preset->yaml);
    const bool own_rotors = static_cast<bool>(vehicle["rotors"]);
    for (const auto& kv : values) {
      const std::string key = kv.first.Scalar();
      if (own_rotors && key == "frame") continue;  // the spec's rotors replace the preset's frame
      if (!vehicle[key]) {
        vehicle[key] = kv.second;
        out.from_preset.push_back(key);
      }
    }
  }
  const bool own_rotors = static_cast<bool>(vehicle["rotors"]);
  std::string missing;
  for (const std::string& key : required_vehicle_keys()) {
    if (own_rotors && (key == "frame" || key == "arm_length")) continue;
    if (!vehicle[key] || vehicle[key].IsNull()) missing += (missing.empty() ? "" : ", ") + key;
  }
  if (!missing.empty()) {
    const std::string first = missing.substr(0, missing.find(','));
    L.fail(vehicle, "vehicle." + first,
           "missing: the vehicle block needs every physical key (missing: " + missing +
               "); give them, or start from a preset (`preset: NAME`, NAME one of " + presets +
               ") and override; rotorforge never fills a vehicle with another vehicle's values");
  }
  return out;
}

}  // namespace

ControllerConfig<double> Spec::controller_config(AttitudeLaw law, bool control_filter) const noexcept {
  ControllerConfig<double> c{};
  c.vehicle = vehicle;
  c.gains = controller.gains;
  c.switching = controller.switching;
  c.law = law;
  c.control_filter = control_filter || controller.control_filter;
  c.sample_period = controller.sample_period;
  c.max_rotor_speed = controller.max_rotor_speed > 0 ? controller.max_rotor_speed
                                                     : std::numeric_limits<double>::infinity();
  c.min_rotor_speed = controller.min_rotor_speed;
  c.max_tilt = controller.max_tilt;
  c.min_vertical_acceleration = controller.min_vertical_acceleration;
  c.desired_angle_raw = controller.desired_angle_raw;
  c.tilt_from_measured_yaw = controller.tilt_from_measured_yaw;
  c.acceleration_limit[2] = controller.yaw_governor_acceleration;
  c.yaw_governor_frequency = controller.yaw_governor_frequency;
  c.reference_ramp = controller.reference_ramp;
  c.integral_limit = controller.integral_limit;
  c.thrust_scaling = controller.thrust_scaling;
  return c;
}

Spec load_spec_text(const std::string& text, const std::string& file) {
  if (text.size() > limits::kMaxSpecBytes)
    throw InputError(file, 0, "SPEC", "the spec has " + std::to_string(text.size()) +
                                          " bytes, more than the limit kMaxSpecBytes = " +
                                          std::to_string(limits::kMaxSpecBytes >> 20) + " MiB");
  YAML::Node root = load_single_document(text, file);
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  check_duplicate_keys(root, "", file);
  Loader L(root, file);
  L.validate_map(root, "");

  Spec s;
  s.file = file;
  s.text = text;
  const CompletedVehicle completed = complete_vehicle(L, root);
  s.preset = completed.preset;
  VehicleParams<double>& v = s.vehicle;
  v.mass = L.number("vehicle.mass");
  v.arm_length = L.number("vehicle.arm_length");
  v.thrust_coefficient = L.number("vehicle.thrust_coefficient");
  v.drag_torque_coefficient = L.number("vehicle.drag_torque_coefficient");
  L.numbers("vehicle.inertia", v.inertia);
  v.rotor_inertia = L.number("vehicle.rotor_inertia");
  L.numbers("vehicle.rotational_drag", v.rotational_drag);
  L.numbers("vehicle.translational_drag", v.translational_drag);
  v.gravity = L.number("vehicle.gravity");
  load_rotors(L, root, v);
  s.plant = L.text("plant.model") == "rigid_body" ? model::PlantModel::kRigidBody : model::PlantModel::kDesign;
  s.ideal_actuators = L.text("plant.actuators") == "ideal";
  v.motor_time_constant = L.number("vehicle.motor_time_constant");
  v.thrust_curve = L.number("vehicle.thrust_curve");
  {
    const std::string lag = L.text("plant.motor_lag");
    const YAML::Node at = L.lookup(root, "plant.motor_lag");
    if (lag == "on" && !(v.motor_time_constant > 0))
      L.fail(at, "plant.motor_lag", "`on` needs vehicle.motor_time_constant > 0 (the rotors' lag in s)");
    if (lag == "on" && s.ideal_actuators)
      L.fail(at, "plant.motor_lag", "`on` needs plant.actuators: clipped (ideal actuators have no rotor speeds to lag)");
    s.motor_lag = lag == "on" || (lag == "auto" && v.motor_time_constant > 0 && !s.ideal_actuators);
  }

  SimulationSettings& sim = s.simulation;
  sim.duration = L.number("simulation.duration");
  sim.step = L.number("simulation.step");
  // A run of more than kMaxStepsPerRun RK4 steps would not finish (and overflows the step count).
  if (!(sim.duration / sim.step <= limits::kMaxStepsPerRun))
    L.fail(L.lookup(root, "simulation.step"), "simulation.step",
           "too small for the duration: more than kMaxStepsPerRun = 1e8 integration steps");
  double init[12];
  L.numbers("simulation.initial_state", init);
  for (int i = 0; i < 12; ++i) sim.initial_state[i] = init[i];
  double window[2];
  L.numbers("simulation.window", window);
  sim.window = {window[0], window[1]};
  if (!(window[1] > window[0]))
    L.fail(L.lookup(root, "simulation.window"), "simulation.window", "the window's end must be after its start");
  sim.divergence_bound = L.number("simulation.divergence_bound");
  sim.transient = L.number("simulation.transient");
  sim.trace_period = L.number("simulation.trace_period");
  sim.seed = static_cast<std::uint64_t>(L.number("simulation.seed"));

  ControllerSettings& c = s.controller;
  L.numbers("controller.c", c.gains.c);
  L.numbers("controller.k", c.gains.k);
  L.numbers("controller.rho", c.gains.rho);
  L.numbers("controller.k_bs", c.gains.k_bs);
  c.gains.boundary_layer = L.number("controller.boundary_layer");
  c.gains.filter_frequency = L.number("controller.command_filter.frequency");
  c.gains.feedforward_frequency = L.number("controller.command_filter.feedforward_frequency");
  c.gains.filter_damping = L.number("controller.command_filter.damping");
  c.gains.control_filter_bandwidth = L.number("controller.control_filter.bandwidth");
  // The key table has already checked the name against sign|saturation|tanh.
  parse_switching(L.text("controller.switching"), c.switching);
  c.control_filter = L.flag("controller.control_filter.enabled");
  c.sample_period = L.number("controller.sample_period");
  L.numbers("controller.eta", c.gains.eta);
  L.numbers("controller.integral", c.gains.integral);
  c.integral_limit = L.number("controller.integral_limit");
  c.thrust_scaling = L.flag("controller.thrust_scaling");
  c.desired_angle_raw = L.text("controller.desired_angle") == "raw";
  c.tilt_from_measured_yaw = L.text("controller.tilt_yaw") == "measured";
  // Read before the yaw governor, whose automatic limit is a share of the yaw authority.
  c.max_rotor_speed = L.number("vehicle.max_rotor_speed");
  c.min_rotor_speed = L.number("vehicle.min_rotor_speed");
  c.yaw_governor_acceleration = 0;
  if (L.flag("controller.yaw_governor.enabled")) {
    c.yaw_governor_acceleration = L.number("controller.yaw_governor.acceleration");
    if (!(c.yaw_governor_acceleration > 0)) {
      const model::Authority a = model::authority(v, c.max_rotor_speed, c.min_rotor_speed);
      c.yaw_governor_acceleration = std::isfinite(a.torque[2]) && a.torque[2] > 0 ? a.torque[2] / 3.0 : 0.0;
    }
  }
  c.yaw_governor_frequency = L.number("controller.yaw_governor.frequency");
  c.reference_ramp = L.number("controller.reference_ramp");
  if (c.max_rotor_speed > 0 && !(c.min_rotor_speed < c.max_rotor_speed))
    L.fail(L.lookup(root, "vehicle.min_rotor_speed"), "vehicle.min_rotor_speed", "must be below vehicle.max_rotor_speed");
  if (const std::optional<VehicleProblem> bad = vehicle_implausibility(v, c.max_rotor_speed)) {
    // A value the preset filled has no line in this spec: point at the preset instead.
    const std::string leaf = bad->key.substr(std::string("vehicle.").size());
    bool preset_value = false;
    for (const std::string& k : completed.from_preset) preset_value = preset_value || k == leaf;
    YAML::Node at = preset_value ? L.lookup(root, "vehicle.preset") : L.lookup(root, bad->key);
    L.fail(at, bad->key, bad->message + (preset_value ? " (value from vehicle.preset " + s.preset + ")" : ""));
  }
  c.max_tilt = L.number("controller.max_tilt");
  c.min_vertical_acceleration = L.number("controller.min_vertical_acceleration");
  {
    const double ratio = c.sample_period / sim.step;
    if (std::fabs(ratio - std::round(ratio)) > 1e-6 || std::round(ratio) < 1)
      L.fail(L.lookup(root, "controller.sample_period"), "controller.sample_period",
             "must be a whole multiple of simulation.step");
  }

  // Scenarios: the built-ins (with the spec's default initial state and seed), then the
  // spec's own; a spec scenario with a built-in's name replaces it.
  for (sim::Scenario b : sim::builtin_scenarios()) {
    if (b.name == "paper-I" || b.name == "paper-II" || b.name == "paper-II-filtered" || b.name == "paper-III")
      b.initial_state = sim.initial_state;
    b.noise.seed = sim.seed;
    s.scenarios.push_back(b);
  }
  if (const YAML::Node list = root["scenarios"]) {
    for (const auto& item : list) {
      sim::Scenario sc;
      sc.duration = sim.duration;
      sc.initial_state = sim.initial_state;
      if (item["base"]) {
        const sim::Scenario* base = sim::find_scenario(s.scenarios, item["base"].as<std::string>());
        if (!base) L.fail(item["base"], "scenarios[].base", "no built-in scenario named `" + item["base"].as<std::string>() + "`");
        sc = *base;
      }
      build_scenario(L, item, s, sc);
      bool replaced = false;
      for (auto& existing : s.scenarios)
        if (existing.name == sc.name) { existing = sc; replaced = true; }
      if (!replaced) s.scenarios.push_back(sc);
    }
  }

  check_work_limits(root, s.scenarios, sim, c.sample_period, file);

  TuningSettings& t = s.tuning;
  t.global_algorithm = L.text("tuning.global_algorithm");
  t.local_algorithm = L.text("tuning.local_algorithm");
  t.budget = static_cast<long>(L.number("tuning.budget"));
  t.global_fraction = L.number("tuning.global_fraction");
  t.seed = static_cast<std::uint64_t>(L.number("tuning.seed"));
  t.threads = static_cast<int>(L.number("tuning.threads"));
  t.scenarios = L.names("tuning.scenarios");
  for (const std::string& n : t.scenarios)
    if (!sim::find_scenario(s.scenarios, n))
      L.fail(L.lookup(root, "tuning.scenarios"), "tuning.scenarios", "no scenario named `" + n + "`");
  t.monte_carlo = static_cast<int>(L.number("tuning.monte_carlo"));
  t.parameters = L.names("tuning.parameters");
  t.tie_xy = L.text("tuning.tie_xy");
  t.start = L.text("tuning.start");
  t.aggregate = L.text("tuning.aggregate");
  t.cost = L.text("tuning.cost");
  t.chattering_weight = L.number("tuning.chattering_weight");
  t.saturation_weight = L.number("tuning.saturation_weight");
  t.tilt_limit = L.number("tuning.tilt_limit");
  t.divergence_penalty = L.number("tuning.divergence_penalty");
  for (const KeyInfo& k : key_table()) {
    if (!k.tunable) continue;
    const std::string name = k.path.substr(std::string("controller.").size());
    std::array<double, 2> b = {k.tune_min, k.tune_max};
    // Gain names may contain a dot; they are single keys of the bounds block.
    YAML::Node o;
    if (root["tuning"] && root["tuning"]["bounds"]) o.reset(root["tuning"]["bounds"][name]);
    if (o && !o.IsNull()) {
      b = {o[0].as<double>(), o[1].as<double>()};
      if (!(b[0] < b[1])) L.fail(o, "tuning.bounds." + name, "inverted bounds: min must be below max");
    }
    t.bounds.emplace_back(name, b);
  }
  t.ipopt = L.flag("tuning.ipopt");
  t.compare_laws = L.flag("tuning.compare_laws");
  t.ipopt_iterations = static_cast<int>(L.number("tuning.ipopt_iterations"));
  t.peak_tilt_limit = L.number("tuning.peak_tilt_limit");
  t.peak_rotor_speed_limit = L.number("tuning.peak_rotor_speed_limit");
  if (const YAML::Node tn = root["tuning"]) t.line = line_of(tn);
  {
    const YAML::Node b = L.lookup(root, "tuning.budget");
    if (const std::string why = tuning_work_problem(s); !why.empty())
      throw InputError(file, b && !b.IsNull() ? line_of(b) : t.line, "tuning.budget", why);
  }

  s.codegen.name_space = L.text("codegen.namespace");
  s.codegen.scalar = L.text("codegen.scalar");
  s.codegen.header = L.text("codegen.header");
  if (s.codegen.header.empty()) s.codegen.header = s.codegen.name_space + ".hpp";

  {
    VerificationPlant vp;
    vp.ideal_actuators = s.ideal_actuators;
    vp.motor_lag_off = L.text("plant.motor_lag") == "off";
    vp.motor_time_constant = s.motor_lag ? v.motor_time_constant : 0.0;
    s.verification = load_verification(root, file, s.scenarios, vp);
  }

  if (const YAML::Node o = root["observer"]) {
    s.observer = o;
    s.observer_line = line_of(o);
  }
  return s;
}

std::string tuning_work_problem(const Spec& s) {
  double steps = 0;
  for (const std::string& n : s.tuning.scenarios)
    if (const sim::Scenario* sc = sim::find_scenario(s.scenarios, n)) steps += sc->duration / s.simulation.step;
  const double work = static_cast<double>(s.tuning.budget) * (1.0 + s.tuning.monte_carlo) * steps;
  if (work <= limits::kMaxTuningSteps) return "";
  char b[240];
  std::snprintf(b, sizeof b,
                "%ld evaluations x %d draws x %.4g steps of the tuning scenarios = %.4g integration steps, more than "
                "the limit kMaxTuningSteps = %.4g",
                s.tuning.budget, 1 + s.tuning.monte_carlo, steps, work, limits::kMaxTuningSteps);
  return b;
}

const char* const kBuiltinSpecName = "<built-in paper spec>";

Spec load_spec(const std::string& path) {
  if (path.empty()) return load_spec_text(builtin_spec_text(), kBuiltinSpecName);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, 0, "SPEC", "is a folder, not a spec file");
  std::string text;
  try {
    text = read_bounded(path, limits::kMaxSpecBytes, "SPEC", "kMaxSpecBytes");
  } catch (const InputError& e) {
    // The spec's own wording for the commonest case.
    if (std::string(e.what()).find("cannot open") != std::string::npos)
      throw InputError(path, 0, "SPEC", "cannot open the spec for reading");
    throw;
  }
  return load_spec_text(text, path);
}

}  // namespace rotorforge::spec
