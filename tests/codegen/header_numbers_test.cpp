// Every number baked into the generated header parses back to the design's exact double
// (double header) or to the float nearest to it (float header).
#include <cstdlib>
#include <cstring>
#include <map>
#include <regex>

#include <gtest/gtest.h>

#include "codegen/design_file.hpp"
#include "tests/cli/cli_runner.hpp"

namespace rotorforge::codegen {
namespace {

// The design's numbers by the name the header assigns them to (`c.<name> = <literal>;`),
// written out here independently of the generator's own tables.
std::map<std::string, double> expected_config(const Design& d) {
  std::map<std::string, double> e;
  const VehicleParams<double>& v = d.vehicle;
  e["vehicle.mass"] = v.mass;
  e["vehicle.arm_length"] = v.arm_length;
  e["vehicle.thrust_coefficient"] = v.thrust_coefficient;
  e["vehicle.drag_torque_coefficient"] = v.drag_torque_coefficient;
  e["vehicle.rotor_inertia"] = v.rotor_inertia;
  e["vehicle.gravity"] = v.gravity;
  for (int i = 0; i < 3; ++i) {
    const std::string k = "[" + std::to_string(i) + "]";
    e["vehicle.inertia" + k] = v.inertia[i];
    e["vehicle.rotational_drag" + k] = v.rotational_drag[i];
    e["vehicle.translational_drag" + k] = v.translational_drag[i];
    e["gains.c" + k] = d.gains.c[i];
    e["gains.k" + k] = d.gains.k[i];
    e["gains.k_bs" + k] = d.gains.k_bs[i];
    e["gains.eta" + k] = d.gains.eta[i];
    e["gains.integral" + k] = d.gains.integral[i];
  }
  for (int i = 0; i < 4; ++i) {
    const std::string k = "[" + std::to_string(i) + "]";
    e["vehicle.rotor_position" + k + "[0]"] = v.rotor_position[i][0];
    e["vehicle.rotor_position" + k + "[1]"] = v.rotor_position[i][1];
    e["vehicle.rotor_spin" + k] = v.rotor_spin[i];
    e["vehicle.rotor_thrust_coefficient" + k] = v.rotor_thrust_coefficient[i];
    e["vehicle.rotor_drag_torque_coefficient" + k] = v.rotor_drag_torque_coefficient[i];
  }
  e["vehicle.motor_time_constant"] = v.motor_time_constant;
  e["vehicle.thrust_curve"] = v.thrust_curve;
  e["min_rotor_speed"] = d.min_rotor_speed;
  e["reference_ramp"] = d.reference_ramp;
  e["integral_limit"] = d.integral_limit;
  e["acceleration_limit[2]"] = d.yaw_governor_acceleration;
  e["yaw_governor_frequency"] = d.yaw_governor_frequency;
  for (int i = 0; i < 6; ++i) e["gains.rho[" + std::to_string(i) + "]"] = d.gains.rho[i];
  e["gains.boundary_layer"] = d.gains.boundary_layer;
  e["gains.filter_frequency"] = d.gains.filter_frequency;
  e["gains.feedforward_frequency"] = d.gains.feedforward_frequency;
  e["gains.filter_damping"] = d.gains.filter_damping;
  e["gains.control_filter_bandwidth"] = d.gains.control_filter_bandwidth;
  e["sample_period"] = d.sample_period;
  e["max_tilt"] = d.max_tilt;
  e["min_vertical_acceleration"] = d.min_vertical_acceleration;
  if (d.max_rotor_speed > 0) e["max_rotor_speed"] = d.max_rotor_speed;
  return e;
}

const std::regex kFloating(R"([-+]?(?:[0-9]+\.[0-9]*(?:[eE][-+]?[0-9]+)?|[0-9]+[eE][-+]?[0-9]+)f?)");

template <class T>
bool parses_to(const std::string& literal, double design_value) {
  const bool is_float = literal.back() == 'f';
  if (is_float != std::is_same<T, float>::value) return false;
  if (is_float) {
    const float back = std::strtof(literal.c_str(), nullptr), nearest = static_cast<float>(design_value);
    return std::memcmp(&back, &nearest, sizeof back) == 0;
  }
  const double back = std::strtod(literal.c_str(), nullptr);
  return std::memcmp(&back, &design_value, sizeof back) == 0;
}

template <class T>
void check_header(const std::string& header_path, const Design& d) {
  const std::string h = testing::read_file(header_path);
  // The configuration: every `c.<name> = <number>;` line, each design number exactly once.
  std::map<std::string, double> expected = expected_config(d);
  const std::size_t begin = h.find("controller_config() noexcept {"), end = h.find("return c;", begin);
  ASSERT_NE(begin, std::string::npos);
  const std::string config = h.substr(begin, end - begin);
  const std::regex assignment(R"(\n\s*c\.([A-Za-z_.\[\]0-9]+) = ([^;]+);)");
  int numbers = 0;
  for (auto it = std::sregex_iterator(config.begin(), config.end(), assignment); it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[1], rhs = (*it)[2];
    if (!std::regex_match(rhs, kFloating)) continue;  // enumerators, bools, infinity
    ASSERT_TRUE(expected.count(name)) << "unexpected number for " << name;
    EXPECT_TRUE(parses_to<T>(rhs, expected[name])) << name << " = " << rhs;
    expected.erase(name);
    ++numbers;
  }
  EXPECT_TRUE(expected.empty()) << expected.size() << " design numbers missing, e.g. " << expected.begin()->first;
  EXPECT_GE(numbers, 30);

  // The sample period.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(h, m, std::regex(R"(static constexpr Scalar kSamplePeriod = ([^;]+);)")));
  EXPECT_TRUE(parses_to<T>(m[1], d.sample_period)) << m[1];

  // The observer's matrices, row-major, entry for entry.
  ASSERT_TRUE(d.observer.has_value());
  const ObserverDesign& o = *d.observer;
  for (const auto& [name, matrix] : std::vector<std::pair<std::string, const Matrix*>>{
           {"kA", &o.A}, {"kB", &o.B}, {"kC", &o.C}, {"kE", &o.E}, {"kL", &o.L}, {"kGammaF", &o.GammaF}}) {
    ASSERT_TRUE(std::regex_search(h, m, std::regex("static constexpr Scalar " + name + R"(\[[0-9]+\] = \{([^}]*)\};)")))
        << name;
    const std::string body = m[1];
    std::size_t i = 0;
    for (auto it = std::sregex_iterator(body.begin(), body.end(), kFloating); it != std::sregex_iterator(); ++it, ++i) {
      ASSERT_LT(i, matrix->data.size()) << name;
      EXPECT_TRUE(parses_to<T>(it->str(), matrix->data[i])) << name << "[" << i << "] = " << it->str();
    }
    EXPECT_EQ(i, matrix->data.size()) << name;
  }
  ASSERT_TRUE(std::regex_search(h, m, std::regex(R"(static constexpr Scalar kSigma = ([^;]+);)")));
  EXPECT_TRUE(parses_to<T>(m[1], o.sigma));
}

Design paper_design_from_file() { return read_design_json(testing::read_file(PAPER_DOUBLE_DESIGN), PAPER_DOUBLE_DESIGN); }

TEST(HeaderNumbers, DoubleHeaderHoldsTheDesignsExactBits) { check_header<double>(PAPER_DOUBLE_HEADER, paper_design_from_file()); }

TEST(HeaderNumbers, FloatHeaderHoldsTheNearestFloats) { check_header<float>(PAPER_FLOAT_HEADER, paper_design_from_file()); }

}  // namespace
}  // namespace rotorforge::codegen
