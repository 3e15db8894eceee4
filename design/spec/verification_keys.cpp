// The `verification:` keys of the key table, written from the parameter table so that the
// loader, docs/spec.md and the defaults agree.
#include "design/spec/verification_keys.hpp"

#include <cstdio>

namespace rotorforge::spec {

namespace {

using Kind = Distribution::Kind;

Distribution fixed(double v) { Distribution d; d.kind = Kind::kFixed; d.value = v; return d; }
Distribution uniform(double lo, double hi) { Distribution d; d.kind = Kind::kUniform; d.min = lo; d.max = hi; return d; }

KeyInfo key(std::string path, KeyType type, std::string def, std::string unit, std::string meaning) {
  KeyInfo k;
  k.path = std::move(path);
  k.type = type;
  k.default_yaml = std::move(def);
  k.unit = std::move(unit);
  k.meaning = std::move(meaning);
  return k;
}

std::string shown(const Distribution& d) {
  char buf[96];
  switch (d.kind) {
    case Kind::kFixed: std::snprintf(buf, sizeof buf, "fixed %g", d.value); break;
    case Kind::kUniform: std::snprintf(buf, sizeof buf, "uniform [%g, %g]", d.min, d.max); break;
    case Kind::kNormal: std::snprintf(buf, sizeof buf, "normal (%g, %g)", d.mean, d.stddev); break;
    case Kind::kTruncatedNormal:
      std::snprintf(buf, sizeof buf, "truncated_normal (%g, %g) on [%g, %g]", d.mean, d.stddev, d.min, d.max);
      break;
  }
  return buf;
}

}  // namespace

const std::array<VerificationParameterInfo, static_cast<std::size_t>(VerificationParameter::kCount)>&
verification_parameters() {
  // The defaults are the campaign of the built-in design: mass +-10 %, inertia -25..+45 %
  // (Section V's scenarios II and III as the extremes), drag +-50 %, motor lag up to 20 ms
  // (small vehicles' ESC and motor; the paper models none), which a plant that flies a lag of
  // its own replaces (verification_loader.cpp).
  static const std::array<VerificationParameterInfo, static_cast<std::size_t>(VerificationParameter::kCount)> t = {{
      {"mass", "", "Plant mass over the nominal", true, uniform(0.9, 1.1)},
      {"inertia_x", "", "Plant J_x over the nominal", true, uniform(0.75, 1.45)},
      {"inertia_y", "", "Plant J_y over the nominal", true, uniform(0.75, 1.45)},
      {"inertia_z", "", "Plant J_z over the nominal", true, uniform(0.75, 1.45)},
      {"drag", "", "Plant rotational and translational drag over the nominal", true, uniform(0.5, 1.5)},
      {"rotor_effectiveness", "", "Each plant rotor's thrust and drag-torque coefficients over the nominal, drawn per rotor",
       true, fixed(1.0)},
      {"motor_time_constant", "s",
       "First-order lag of every rotor of the draw's plant, flown instead of the plant's own (0: none; needs "
       "plant.actuators: clipped; left out: fixed at vehicle.motor_time_constant when the plant flies it, at 0 with "
       "ideal actuators or plant.motor_lag: off, else the default)",
       false, uniform(0.0, 0.02)},
      {"wind_speed", "m/s", "Mean horizontal wind speed, blowing from a direction drawn uniformly", false, fixed(0.0)},
      {"gust_intensity", "m/s", "Standard deviation of the gusts on each axis (Gauss-Markov, verification.gust_time_constant)",
       false, fixed(0.0)},
      {"initial_position", "m", "Offset of the start position, drawn per axis x, y, z", false, fixed(0.0)},
      {"initial_attitude", "rad", "Offset of the start roll, pitch and yaw, drawn per axis", false, fixed(0.0)},
  }};
  return t;
}

void add_verification_keys(std::vector<KeyInfo>& t) {
  t.push_back(key("verification", KeyType::kBlock, "", "", "Monte Carlo campaign of `rotorforge verify` (docs/verification.md)"));
  {
    KeyInfo k = key("verification.draws", KeyType::kInteger, "100", "", "Draws of the campaign (--draws overrides)");
    k.min = 1; k.max = 1e8;
    t.push_back(k);
  }
  {
    KeyInfo k = key("verification.seed", KeyType::kInteger, "1", "", "Seed of every draw's random streams (--seed overrides)");
    k.min = 0; k.max = 4294967295.0;
    t.push_back(k);
  }
  t.push_back(key("verification.scenarios", KeyType::kStringList, "[paper-I]", "", "Scenarios flown for every draw"));
  t.push_back(key("verification.parameters", KeyType::kBlock, "", "", "Distribution of each uncertain parameter"));
  for (const VerificationParameterInfo& p : verification_parameters()) {
    const std::string base = std::string("verification.parameters.") + p.key;
    t.push_back(key(base, KeyType::kBlock, "", p.unit,
                    std::string(p.meaning) + "; default " + shown(p.default_distribution)));
    KeyInfo d = key(base + ".distribution", KeyType::kString, "", "",
                    "fixed (value), uniform (min, max), normal (mean, stddev) or truncated_normal (mean, stddev, min, max)");
    d.choices = "fixed|uniform|normal|truncated_normal";
    t.push_back(d);
    for (const char* field : {"value", "min", "max", "mean", "stddev"}) {
      KeyInfo k = key(base + "." + field, KeyType::kNumber, "", p.unit, std::string("Distribution's ") + field);
      k.min = -1e6; k.max = 1e6;
      if (std::string(field) == "stddev") { k.min = 0; k.min_exclusive = true; }
      t.push_back(k);
    }
  }
  {
    KeyInfo k = key("verification.gust_time_constant", KeyType::kNumber, "2.0", "s", "Correlation time of the gusts");
    k.min = 0; k.min_exclusive = true; k.max = 1e4;
    t.push_back(k);
  }
  t.push_back(key("verification.sensor_noise", KeyType::kBlock, "", "",
                  "White Gaussian noise on what the controller measures, one sample per control step"));
  const struct { const char* name; const char* def; const char* unit; const char* meaning; } noise[] = {
      {"angle", "0.0005", "rad", "Standard deviation on roll, pitch and yaw"},
      {"rate", "0.002", "rad/s", "Standard deviation on the Euler-angle rates"},
      {"position", "0.001", "m", "Standard deviation on x, y, z"},
      {"velocity", "0.003", "m/s", "Standard deviation on the velocities"}};
  for (const auto& n : noise) {
    KeyInfo k = key(std::string("verification.sensor_noise.") + n.name, KeyType::kNumber, n.def, n.unit, n.meaning);
    k.min = 0; k.max = 1e3;
    t.push_back(k);
  }
  t.push_back(key("verification.criteria", KeyType::kBlock, "", "", "Pass criteria, each scenario over its metrics window"));
  const struct { const char* name; const char* def; double max; const char* unit; const char* meaning; } crit[] = {
      {"max_rms_position_error", "0.1", 1e6, "m", "RMS position error at most this"},
      {"max_position_error", "0.5", 1e6, "m", "Largest position error at most this"},
      {"max_saturation_after_transient", "0.05", 1, "",
       "Share of control steps after simulation.transient whose rotor request leaves the limits, at most this"}};
  for (const auto& c : crit) {
    KeyInfo k = key(std::string("verification.criteria.") + c.name, KeyType::kNumber, c.def, c.unit, c.meaning);
    k.min = 0; k.max = c.max;
    t.push_back(k);
  }
}

}  // namespace rotorforge::spec
