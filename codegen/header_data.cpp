#include "codegen/header_data.hpp"

#include <cctype>

#include "codegen/fnv1a.hpp"
#include "codegen/gain_fields.hpp"
#include "design/common/version.hpp"
#include "design/spec/key_table.hpp"

namespace rotorforge::codegen {

namespace {

// "m [kg]" from the key table's meaning and unit of a spec key. The table's meaning may end
// in a note on where the key's default comes from ("(ERRATA default)"); the header holds
// the design's value, which need not be that default, so the note is left out.
std::string key_comment(const std::string& key_path) {
  const spec::KeyInfo* k = spec::find_key(key_path);
  if (!k) return "";
  std::string meaning = k->meaning;
  const std::size_t open = meaning.rfind(" (");
  if (open != std::string::npos && meaning.back() == ')' && meaning.find("default", open) != std::string::npos)
    meaning.erase(open);
  return k->unit.empty() ? meaning : meaning + " [" + k->unit + "]";
}

Json line(const std::string& lhs, const std::string& rhs, const std::string& comment) {
  Json l = Json::object();
  l["lhs"] = lhs;
  l["rhs"] = rhs;
  l["has_comment"] = !comment.empty();
  l["comment"] = comment;
  return l;
}

Json group(const std::string& title, Json lines) {
  Json g = Json::object();
  g["title"] = title;
  g["lines"] = std::move(lines);
  return g;
}

std::string doc_list(const double* v, std::size_t n) {
  if (n == 1) return doc_number(v[0]);
  std::string s = "[";
  for (std::size_t i = 0; i < n; ++i) s += (i ? ", " : "") + doc_number(v[i]);
  return s + "]";
}

std::string range_text(const GainMetadata& m) {
  return std::string(m.min_exclusive ? "(" : "[") + doc_number(m.min) + ", " + doc_number(m.max) + "]";
}

Json vehicle_group(const VehicleParams<double>& v, ScalarType t) {
  Json lines = Json::array();
  auto scalar = [&](const char* member, double x) {
    lines.push_back(line(std::string("vehicle.") + member, scalar_literal(x, t), key_comment(std::string("vehicle.") + member)));
  };
  auto triple = [&](const char* member, const double (&x)[3]) {
    for (int i = 0; i < 3; ++i)
      lines.push_back(line(std::string("vehicle.") + member + "[" + std::to_string(i) + "]", scalar_literal(x[i], t),
                           i == 0 ? key_comment(std::string("vehicle.") + member) : ""));
  };
  scalar("mass", v.mass);
  scalar("arm_length", v.arm_length);
  scalar("thrust_coefficient", v.thrust_coefficient);
  scalar("drag_torque_coefficient", v.drag_torque_coefficient);
  triple("inertia", v.inertia);
  scalar("rotor_inertia", v.rotor_inertia);
  triple("rotational_drag", v.rotational_drag);
  triple("translational_drag", v.translational_drag);
  scalar("gravity", v.gravity);
  for (int i = 0; i < 4; ++i) {
    const std::string r = "[" + std::to_string(i) + "]";
    const std::string name = "rotor " + std::to_string(i + 1);
    lines.push_back(line("vehicle.rotor_position" + r + "[0]", scalar_literal(v.rotor_position[i][0], t), name + " x [m], body frame x forward"));
    lines.push_back(line("vehicle.rotor_position" + r + "[1]", scalar_literal(v.rotor_position[i][1], t), name + " y [m], body frame y left"));
    lines.push_back(line("vehicle.rotor_spin" + r, scalar_literal(v.rotor_spin[i], t),
                         name + (v.rotor_spin[i] > 0 ? " spins counter-clockwise seen from above" : " spins clockwise seen from above")));
    lines.push_back(line("vehicle.rotor_thrust_coefficient" + r, scalar_literal(v.rotor_thrust_coefficient[i], t), name + " kappa [N s^2/rad^2]"));
    lines.push_back(line("vehicle.rotor_drag_torque_coefficient" + r, scalar_literal(v.rotor_drag_torque_coefficient[i], t), name + " tau [N m s^2/rad^2]"));
  }
  scalar("motor_time_constant", v.motor_time_constant);
  scalar("thrust_curve", v.thrust_curve);
  return group("Vehicle the controller is designed for (runtime/vehicle.hpp, Table 1)", lines);
}

const char* switching_enum(Switching s) {
  switch (s) {
    case Switching::kSign: return "rotorforge::Switching::kSign";
    case Switching::kSaturation: return "rotorforge::Switching::kSaturation";
    case Switching::kTanh: return "rotorforge::Switching::kTanh";
  }
  return "";
}

Json settings_group(const Design& d, ScalarType t) {
  const bool bs = d.law == AttitudeLaw::kBackstepping;
  Json lines = Json::array();
  lines.push_back(line("switching", switching_enum(d.switching), "sw(s) of (43): sign, sat(s/Phi) or tanh(s/Phi)"));
  lines.push_back(line("law", bs ? "rotorforge::AttitudeLaw::kBackstepping" : "rotorforge::AttitudeLaw::kSlidingMode",
                       bs ? "standard backstepping attitude law" : "sliding-mode attitude law (43)"));
  lines.push_back(line("control_filter", d.control_filter ? "true" : "false", "b/(s+b) on U1..U3 (Fig. 5(b))"));
  lines.push_back(line("sample_period", scalar_literal(d.sample_period, t), "h [s]"));
  lines.push_back(line("max_rotor_speed",
                       d.max_rotor_speed > 0 ? scalar_literal(d.max_rotor_speed, t)
                                             : std::string("std::numeric_limits<Scalar>::infinity()"),
                       d.max_rotor_speed > 0 ? "Omega_max [rad/s]" : "Omega_max [rad/s]: no limit"));
  lines.push_back(line("min_rotor_speed", scalar_literal(d.min_rotor_speed, t), "Omega_min [rad/s]"));
  lines.push_back(line("max_tilt", scalar_literal(d.max_tilt, t), "limit on |phi_d| and |theta_d| [rad]"));
  lines.push_back(line("desired_angle_raw", d.desired_angle_raw ? "true" : "false",
                       d.desired_angle_raw ? "attitude error on the raw desired roll/pitch" : "attitude error on the filtered desired roll/pitch"));
  lines.push_back(line("thrust_scaling", d.thrust_scaling ? "true" : "false",
                       d.thrust_scaling ? "v2, v4 scaled by the z integral's thrust estimate" : "no thrust scaling"));
  lines.push_back(line("tilt_from_measured_yaw", d.tilt_from_measured_yaw ? "true" : "false",
                       d.tilt_from_measured_yaw ? "(41) inverted with the measured yaw" : "(41) inverted with psi_r (Remark 3.1)"));
  lines.push_back(line("acceleration_limit[2]", scalar_literal(d.yaw_governor_acceleration, t),
                       "yaw governor acceleration limit [rad/s^2] (0: off)"));
  lines.push_back(line("yaw_governor_frequency", scalar_literal(d.yaw_governor_frequency, t), "yaw governor wn [rad/s]"));
  lines.push_back(line("reference_ramp", scalar_literal(d.reference_ramp, t), "ramp-in from the start state [s] (0: none)"));
  lines.push_back(line("integral_limit", scalar_literal(d.integral_limit, t), "anti-windup bound on lambda zeta [m/s]"));
  lines.push_back(line("min_vertical_acceleration", scalar_literal(d.min_vertical_acceleration, t),
                       "lower limit on v6 (ERRATA 11) [m/s^2]"));
  return group("Settings (runtime/controller.hpp)", lines);
}

struct NamedMatrix {
  const char* name;
  const char* title;
  const Matrix* m;
};

// The observer matrices as the templates print them: one line of literals per row.
template <std::size_t K>
Json matrix_list(const NamedMatrix (&mats)[K], ScalarType t) {
  Json list = Json::array();
  for (const NamedMatrix& n : mats) {
    Json rows = Json::array();
    for (int r = 0; r < n.m->rows; ++r) {
      std::string entries;
      for (int c = 0; c < n.m->cols; ++c) entries += (c ? ", " : "") + scalar_literal(n.m->at(r, c), t);
      entries += ",";
      rows.push_back(Json{{"entries", entries}});
    }
    list.push_back(Json{{"name", n.name},
                        {"title", std::string(n.title) + ", " + std::to_string(n.m->rows) + " x " +
                                      std::to_string(n.m->cols)},
                        {"size", std::to_string(n.m->rows * n.m->cols)},
                        {"rows", rows}});
  }
  return list;
}

}  // namespace

std::string doc_number(double x) { return Json(x).dump(); }

std::string include_guard(const std::string& name_space, const std::string& header) {
  std::string h;
  for (char c : header) h += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : '_';
  return "ROTORFORGE_GENERATED_" + name_space + "_" + h;
}

Json controller_header_data(const Design& d, ScalarType t, const Amalgamation& runtime,
                            const std::vector<StatusBit>& status_bits, const std::string& observer_class,
                            const std::string& rotor_observer_class) {
  Json j = Json::object();
  j["header"] = d.codegen.header;
  j["namespace"] = d.codegen.name_space;
  j["scalar"] = scalar_name(t);
  j["tool_version"] = d.tool_version;
  j["generator_version"] = kVersion;
  j["spec_hash"] = hash_hex(d.spec.hash);
  j["spec_hash_algorithm"] = kSpecHashAlgorithm;
  j["law_text"] = d.law == AttitudeLaw::kBackstepping ? "standard backstepping (no switching term)"
                                                       : std::string("sliding mode (43), ") + switching_name(d.switching) +
                                                             " switching";
  j["has_observer"] = d.observer.has_value();
  j["sample_period"] = scalar_literal(d.sample_period, t);
  j["sample_period_text"] = doc_number(d.sample_period);
  j["guard"] = include_guard(d.codegen.name_space, d.codegen.header);
  j["runtime_code"] = runtime.code;
  j["observer_class"] = observer_class;
  j["rotor_observer_class"] = rotor_observer_class;
  // The class's API in the top comment: placed by a variable, not a section, so that a design
  // without the block gives its header unchanged (a false section leaves an empty line).
  j["rotor_api_comment"] =
      d.rotor_observer
          ? "//   class FaultTolerantController {      // Controller + the all-rotor fault observer\n"
            "//    public:\n"
            "//     static constexpr Scalar kSamplePeriod;  // as Controller's\n"
            "//     FaultTolerantController() noexcept;  void reset() noexcept;\n"
            "//     // Controller::update with every input-fault estimate subtracted (compensation on)\n"
            "//     Command update(const Scalar (&x)[12], const Reference& r) noexcept;\n"
            "//     // f1..f3 [rad/s^2] on U1..U3, f4 [m/s^2] the vertical acceleration fault\n"
            "//     const Scalar* input_fault_estimates() const noexcept;\n"
            "//     void set_compensation(bool on) noexcept;  // off: the observer only watches\n"
            "//     bool compensation() const noexcept;\n"
            "//     MotorOutputs motor_outputs(const Command& c) const noexcept;\n"
            "//   };\n"
          : "";

  Json includes = Json::array();
  for (const std::string& h : runtime.std_includes) includes.push_back(Json{{"name", h}});
  j["std_includes"] = includes;

  Json bits = Json::array();
  for (const StatusBit& b : status_bits) {
    Json doc = Json::array();
    for (const std::string& l : b.doc) doc.push_back(Json{{"line", l}});
    bits.push_back(Json{{"name", b.name}, {"value", b.value}, {"doc", doc}});
  }
  j["status_bits"] = bits;

  Json rotors = Json::array();
  for (int i = 0; i < 4; ++i)
    rotors.push_back(Json{{"number", std::to_string(i + 1)},
                          {"x", doc_number(d.vehicle.rotor_position[i][0])},
                          {"y", doc_number(d.vehicle.rotor_position[i][1])},
                          {"spin", d.vehicle.rotor_spin[i] > 0 ? "counter-clockwise" : "clockwise"}});
  j["rotors"] = rotors;
  j["thrust_curve_text"] = doc_number(d.vehicle.thrust_curve);
  if (d.max_rotor_speed > 0) {
    double max_thrust[4];
    for (int i = 0; i < 4; ++i) max_thrust[i] = d.vehicle.rotor_thrust_coefficient[i] * d.max_rotor_speed * d.max_rotor_speed;
    j["max_thrust_text"] = doc_list(max_thrust, 4);
  } else {
    j["max_thrust_text"] = "none (no limit)";
  }

  Json gains = Json::array();
  Json groups = Json::array();
  groups.push_back(vehicle_group(d.vehicle, t));
  ControllerGains<double> g = d.gains;
  const auto& fields = gain_fields();
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const GainField& f = fields[i];
    const GainMetadata& m = d.gain_metadata.at(i);
    const double* v = f.values(g);
    Json doc = Json::object();
    doc["name"] = f.name;
    doc["value"] = doc_list(v, static_cast<std::size_t>(f.size));
    doc["unit"] = m.unit.empty() ? "-" : m.unit;
    doc["meaning"] = m.meaning;
    doc["default"] = doc_list(m.default_value.data(), m.default_value.size());
    doc["range"] = range_text(m);
    gains.push_back(doc);
    Json lines = Json::array();
    for (int k = 0; k < f.size; ++k)
      lines.push_back(line("gains." + f.member + (f.size > 1 ? "[" + std::to_string(k) + "]" : ""),
                           scalar_literal(v[k], t), ""));
    groups.push_back(group(f.name + " [" + (m.unit.empty() ? "-" : m.unit) + "]: " + m.meaning, lines));
  }
  groups.push_back(settings_group(d, t));
  j["gains"] = gains;
  j["config_groups"] = groups;
  return j;
}

Json fault_observer_data(const ObserverDesign& o, ScalarType t) {
  Json j = Json::object();
  j["model"] = o.model;
  j["law_text"] = o.law == "fast" ? "fast (PI): df^/dt = -Gamma F (de_y/dt + sigma e_y)"
                                  : "adaptive (49): df^/dt = -Gamma F e_y";
  j["law_enum"] = o.law == "fast" ? "rotorforge::FaultLaw::kFast" : "rotorforge::FaultLaw::kAdaptive";
  j["n"] = std::to_string(o.state_size());
  j["m"] = std::to_string(o.input_size());
  j["p"] = std::to_string(o.output_size());
  j["r"] = std::to_string(o.fault_size());
  j["sample_period"] = scalar_literal(o.sample_period, t);
  j["sigma"] = scalar_literal(o.sigma, t);
  const bool passed = o.certificate.at("passed").get<bool>();
  j["certificate_text"] = passed ? "passed" : "FAILED";
  j["io_text"] = (o.model == "takeoff" || o.model == "takeoff-printed")
                     ? "Take-off model (58)-(60): y = [z, dz] [m, m/s], u = U4 - g [m/s^2], f the thrust fault [m/s^2]."
                     : "y: the measured outputs of model (44), u: its inputs, f: the faults.";
  const NamedMatrix mats[] = {{"kA", "A of (44)", &o.A},
                             {"kB", "B of (44)", &o.B},
                             {"kC", "C of (44)", &o.C},
                             {"kE", "E of (44), the fault distribution", &o.E},
                             {"kL", "L = P^-1 Y of (52)", &o.L},
                             {"kGammaF", "Gamma F of the fault law (49)", &o.GammaF}};
  const Json list = matrix_list(mats, t);
  j["matrices"] = list;
  return j;
}

Json rotor_observer_data(const RotorObserverBlock& o, ScalarType t) {
  Json j = Json::object();
  j["law_text"] = o.law == "fast" ? "fast (PI): df^/dt = -Gamma F (de_y/dt + sigma e_y)"
                                  : "adaptive (49): df^/dt = -Gamma F e_y";
  j["law_enum"] = o.law == "fast" ? "rotorforge::FaultLaw::kFast" : "rotorforge::FaultLaw::kAdaptive";
  j["sample_period"] = scalar_literal(o.sample_period, t);
  j["sigma"] = scalar_literal(o.sigma, t);
  j["decay_rate_text"] = doc_number(o.decay_rate);
  j["spectral_radius_text"] = doc_number(o.spectral_radius);
  const NamedMatrix mats[] = {{"kA", "A of the all-rotor model (44)", &o.A},
                             {"kB", "B, the known inputs' distribution", &o.B},
                             {"kC", "C, every state measured", &o.C},
                             {"kE", "E, the fault distribution", &o.E},
                             {"kL", "L = P^-1 Y of (52)", &o.L},
                             {"kGammaF", "Gamma F of the fault law", &o.GammaF}};
  j["matrices"] = matrix_list(mats, t);
  return j;
}

}  // namespace rotorforge::codegen
