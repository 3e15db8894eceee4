#include "design/spec/verification_loader.hpp"

#include <cmath>

#include "design/common/errors.hpp"
#include "design/spec/key_table.hpp"
#include "design/spec/verification_keys.hpp"

namespace rotorforge::spec {

namespace {

int verification_line(const YAML::Node& n) { return n && n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

// The node at a dotted path below n, or a null node when a part is missing.
YAML::Node child_at(const YAML::Node& n, const std::string& rel) {
  if (!n || !n.IsMap()) return YAML::Node();
  const std::size_t dot = rel.find('.');
  const YAML::Node child = n[rel.substr(0, dot)];
  if (!child) return YAML::Node();
  return dot == std::string::npos ? child : child_at(child, rel.substr(dot + 1));
}

// A key of the block, or the table's default when absent.
YAML::Node verification_value(const YAML::Node& block, const std::string& rel) {
  const YAML::Node n = child_at(block, rel);
  if (n && !n.IsNull() && !n.IsMap()) return n;
  const KeyInfo* k = find_key("verification." + rel);
  return YAML::Load(k ? k->default_yaml : std::string());
}

Distribution::Kind kind_from_name(const std::string& s) {
  if (s == "uniform") return Distribution::Kind::kUniform;
  if (s == "normal") return Distribution::Kind::kNormal;
  if (s == "truncated_normal") return Distribution::Kind::kTruncatedNormal;
  return Distribution::Kind::kFixed;
}

Distribution load_distribution(const YAML::Node& n, const std::string& file, const std::string& path,
                               const VerificationParameterInfo& info) {
  auto fail = [&](const YAML::Node& at, const std::string& field, const std::string& what) {
    throw InputError(file, verification_line(at), path + (field.empty() ? "" : "." + field), what);
  };
  if (!n["distribution"]) fail(n, "distribution", "give the distribution: fixed, uniform, normal or truncated_normal");
  Distribution d;
  const std::string kind = n["distribution"].as<std::string>();
  d.kind = kind_from_name(kind);
  std::vector<std::string> needed;
  switch (d.kind) {
    case Distribution::Kind::kFixed: needed = {"value"}; break;
    case Distribution::Kind::kUniform: needed = {"min", "max"}; break;
    case Distribution::Kind::kNormal: needed = {"mean", "stddev"}; break;
    case Distribution::Kind::kTruncatedNormal: needed = {"mean", "stddev", "min", "max"}; break;
  }
  for (const char* f : {"value", "min", "max", "mean", "stddev"}) {
    bool is_needed = false;
    for (const std::string& x : needed) is_needed = is_needed || x == f;
    if (is_needed && !n[f]) fail(n, f, "a " + kind + " distribution needs `" + f + "`");
    if (!is_needed && n[f]) fail(n[f], f, "a " + kind + " distribution has no `" + f + "`");
  }
  auto get = [&](const char* f) { return n[f] ? n[f].as<double>() : 0.0; };
  d.value = get("value");
  d.min = get("min");
  d.max = get("max");
  d.mean = get("mean");
  d.stddev = get("stddev");
  if ((d.kind == Distribution::Kind::kUniform || d.kind == Distribution::Kind::kTruncatedNormal) && !(d.min < d.max))
    fail(n["max"], "max", "must be above min");
  if (d.kind == Distribution::Kind::kTruncatedNormal && normal_mass(d.mean, d.stddev, d.min, d.max) < 1e-3)
    fail(n, "", "the truncated normal keeps less than 0.1 % of its mass in [min, max]: move the mean or widen the bounds");
  if (info.scale) {
    const bool positive = d.kind == Distribution::Kind::kFixed    ? d.value > 0
                          : d.kind == Distribution::Kind::kNormal ? d.mean > 6 * d.stddev
                                                                  : d.min > 0;
    if (!positive)
      fail(n, "", "a ratio to the nominal value must stay positive (fixed value > 0, min > 0, or a normal with mean > "
                  "6 stddev)");
  }
  if (d.kind == Distribution::Kind::kFixed) {
    d.min = d.max = d.mean = d.value;
  }
  return d;
}

// The drawn motor time constant replaces the plant's own lag in each draw (0: none), so it
// must be a time constant (never negative) and the rotors must have speeds to lag. Left out,
// the campaign keeps the plant's own lag: none with ideal actuators or plant.motor_lag: off,
// vehicle.motor_time_constant when the plant flies one, and the table's default (up to
// 20 ms) for clipped rotors whose lag nobody identified.
void load_motor_lag(const YAML::Node& params, const YAML::Node& block, const std::string& file,
                    const VerificationPlant& plant, VerificationSettings& v) {
  const std::string path = "verification.parameters.motor_time_constant";
  Distribution& d = v.parameters[static_cast<std::size_t>(VerificationParameter::kMotorTimeConstant)];
  const YAML::Node n = params && params.IsMap() ? params["motor_time_constant"] : YAML::Node();
  if (!(n && n.IsMap())) {
    Distribution own;
    own.kind = Distribution::Kind::kFixed;
    own.value = own.min = own.max = own.mean = 0.0;
    if (plant.ideal_actuators || plant.motor_lag_off) d = own;
    else if (plant.motor_time_constant > 0) {
      own.value = own.min = own.max = own.mean = plant.motor_time_constant;
      d = own;
    }
    return;
  }
  auto fail = [&](const YAML::Node& at, const std::string& field, const std::string& what) {
    throw InputError(file, verification_line(at ? at : (n ? n : block)), path + field, what);
  };
  if (d.kind == Distribution::Kind::kNormal)
    fail(n["distribution"], ".distribution",
         "a normal can draw a negative time constant; use truncated_normal with min >= 0, uniform or fixed");
  if (d.kind == Distribution::Kind::kFixed && !(d.value >= 0))
    fail(n["value"], ".value", "a time constant is at least 0 s (0: no lag)");
  if (d.kind != Distribution::Kind::kFixed && !(d.min >= 0))
    fail(n["min"], ".min", "a time constant is at least 0 s (0: no lag)");
  const bool lags = !(d.kind == Distribution::Kind::kFixed && d.value == 0.0);
  if (lags && plant.ideal_actuators)
    fail(n, "", "a drawn motor lag needs plant.actuators: clipped (ideal actuators have no rotor speeds to lag); "
                "set plant.actuators: clipped, or leave motor_time_constant out or fix it at 0");
}

}  // namespace

double normal_mass(double mean, double stddev, double min, double max) noexcept {
  const double s = stddev * std::sqrt(2.0);
  return 0.5 * (std::erf((max - mean) / s) - std::erf((min - mean) / s));
}

VerificationSettings load_verification(const YAML::Node& root, const std::string& file,
                                       const std::vector<sim::Scenario>& scenarios, const VerificationPlant& plant) {
  VerificationSettings v;
  const YAML::Node block = root["verification"];
  v.line = verification_line(block);
  v.draws = verification_value(block, "draws").as<long>();
  v.seed = verification_value(block, "seed").as<std::uint64_t>();
  for (const auto& e : verification_value(block, "scenarios")) v.scenarios.push_back(e.as<std::string>());
  if (v.scenarios.empty()) throw InputError(file, v.line, "verification.scenarios", "give at least one scenario");
  for (const std::string& name : v.scenarios) {
    bool found = false;
    for (const sim::Scenario& s : scenarios) found = found || s.name == name;
    if (!found) {
      std::vector<std::string> names;
      for (const sim::Scenario& s : scenarios) names.push_back(s.name);
      std::string msg = "no scenario named `" + name + "`";
      const std::string s = suggest(name, names);
      if (!s.empty()) msg += "; did you mean `" + s + "`?";
      throw InputError(file, verification_line(block ? block["scenarios"] : block), "verification.scenarios", msg);
    }
  }
  const auto& table = verification_parameters();
  const YAML::Node params = block && block.IsMap() ? block["parameters"] : YAML::Node();
  for (std::size_t i = 0; i < table.size(); ++i) {
    const std::string path = std::string("verification.parameters.") + table[i].key;
    const YAML::Node n = params && params.IsMap() ? params[table[i].key] : YAML::Node();
    v.parameters[i] = n && n.IsMap() ? load_distribution(n, file, path, table[i]) : table[i].default_distribution;
    if (v.parameters[i].kind == Distribution::Kind::kFixed) {
      Distribution& d = v.parameters[i];
      d.min = d.max = d.mean = d.value;
    }
  }
  load_motor_lag(params, block, file, plant, v);
  v.gust_time_constant = verification_value(block, "gust_time_constant").as<double>();
  v.sensor_angle = verification_value(block, "sensor_noise.angle").as<double>();
  v.sensor_rate = verification_value(block, "sensor_noise.rate").as<double>();
  v.sensor_position = verification_value(block, "sensor_noise.position").as<double>();
  v.sensor_velocity = verification_value(block, "sensor_noise.velocity").as<double>();
  v.max_rms_position_error = verification_value(block, "criteria.max_rms_position_error").as<double>();
  v.max_position_error = verification_value(block, "criteria.max_position_error").as<double>();
  v.max_saturation_after_transient = verification_value(block, "criteria.max_saturation_after_transient").as<double>();
  return v;
}

}  // namespace rotorforge::spec
