// One Monte Carlo draw: its parameter values, drawn from the spec's distributions
// (verification_settings.hpp) with the draw's counter streams, and the scenario it turns a
// base scenario into. Each parameter has its own stream (its index in the parameter table),
// each scenario its own noise and gust streams, so a draw's values depend only on the seed
// and the draw index: a draw replays alone and on any thread or rank.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "design/sim/scenario.hpp"
#include "design/spec/verification_settings.hpp"

namespace rotorforge::verify {

struct DrawParameters {
  double mass_scale = 1.0;
  std::array<double, 3> inertia_scale = {1, 1, 1};
  double drag_scale = 1.0;
  std::array<double, 4> rotor_effectiveness = {1, 1, 1, 1};
  double motor_time_constant = 0.0;      // [s]
  std::array<double, 2> wind = {0, 0};   // mean wind x, y [m/s]
  double gust_intensity = 0.0;           // [m/s]
  std::array<double, 3> initial_position = {0, 0, 0};  // offsets [m]
  std::array<double, 3> initial_attitude = {0, 0, 0};  // roll, pitch, yaw offsets [rad]

  static constexpr int kSize = 19;
  // draws.csv column names, in to_array order.
  static const std::array<const char*, kSize>& names();
  std::array<double, kSize> to_array() const noexcept;
  static DrawParameters from_array(const double* v) noexcept;
};

DrawParameters sample_parameters(const spec::VerificationSettings& v, std::uint64_t seed, std::uint64_t draw);

// The base scenario with the draw's plant, wind, sensor noise, start offsets and noise seed.
// scenario_index (the scenario's place in verification.scenarios) keys its noise streams.
sim::Scenario perturbed_scenario(const sim::Scenario& base, const DrawParameters& p, const spec::VerificationSettings& v,
                                 std::uint64_t seed, std::uint64_t draw, std::size_t scenario_index);


}  // namespace rotorforge::verify
