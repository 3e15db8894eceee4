// The `verification:` block of a spec: the Monte Carlo campaign of `rotorforge verify`. Each
// uncertain parameter has a distribution; the scenarios are flown for every draw; a draw
// passes when every scenario meets the pass criteria (docs/verification.md).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rotorforge::spec {

struct Distribution {
  enum class Kind { kFixed, kUniform, kNormal, kTruncatedNormal };
  Kind kind = Kind::kFixed;
  double value = 0.0;           // kFixed
  double min = 0.0, max = 0.0;  // kUniform, kTruncatedNormal
  double mean = 0.0, stddev = 0.0;  // kNormal, kTruncatedNormal
};

// The drawn parameters, in the order of their counter streams (the stream of a parameter is
// its index here, so adding a parameter at the end leaves earlier draws unchanged).
enum class VerificationParameter {
  kMass,                // plant mass / nominal
  kInertiaX,            // plant J_x / nominal
  kInertiaY,
  kInertiaZ,
  kDrag,                // plant rotational and translational drag / nominal
  kRotorEffectiveness,  // plant kappa_i, tau_i / nominal, drawn for each rotor
  kMotorTimeConstant,   // first-order motor lag [s]
  kWindSpeed,           // mean horizontal wind [m/s], direction uniform in [0, 2 pi)
  kGustIntensity,       // gust standard deviation per axis [m/s]
  kInitialPosition,     // start offset of x, y, z [m], drawn for each axis
  kInitialAttitude,     // start offset of roll, pitch, yaw [rad], drawn for each axis
  kCount
};

struct VerificationParameterInfo {
  const char* key;   // verification.parameters.<key>
  const char* unit;
  const char* meaning;
  bool scale;        // a ratio to the nominal value: must stay positive
  Distribution default_distribution;
};
const std::array<VerificationParameterInfo, static_cast<std::size_t>(VerificationParameter::kCount)>&
verification_parameters();

struct VerificationSettings {
  long draws = 100;
  std::uint64_t seed = 1;
  std::vector<std::string> scenarios;
  std::array<Distribution, static_cast<std::size_t>(VerificationParameter::kCount)> parameters{};
  double gust_time_constant = 2.0;  // [s]
  // Measurement noise standard deviations (design/sim/sensor_noise.hpp).
  double sensor_angle = 0, sensor_rate = 0, sensor_position = 0, sensor_velocity = 0;
  // Pass criteria, per scenario over its metrics window.
  double max_rms_position_error = 0.1;    // [m]
  double max_position_error = 0.5;        // [m]
  double max_saturation_after_transient = 0.05;  // share of control steps after simulation.transient
  int line = 0;  // line of the block (0: absent)

  const Distribution& parameter(VerificationParameter p) const noexcept {
    return parameters[static_cast<std::size_t>(p)];
  }
};

}  // namespace rotorforge::spec
