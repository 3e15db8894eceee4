// The spec's `verification:` block (keys and bounds already checked against the key table)
// into VerificationSettings, with what the table cannot check: each distribution has the
// fields its kind needs and no others, min < max, a truncated normal keeps a usable share of
// its mass, a scale factor stays positive, a drawn motor lag is never negative and has rotors
// to act on, the scenarios exist. InputError names the file, line and key.
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "design/sim/scenario.hpp"
#include "design/spec/verification_settings.hpp"

namespace rotorforge::spec {

// What the spec's plant says about the rotors' lag, which decides the campaign's
// motor_time_constant when the block does not draw one, and whether a drawn one can fly.
struct VerificationPlant {
  bool ideal_actuators = false;  // plant.actuators: ideal (no rotor speeds to lag)
  bool motor_lag_off = false;    // plant.motor_lag: off, said so
  double motor_time_constant = 0.0;  // the lag the nominal plant flies [s] (0: none)
};

VerificationSettings load_verification(const YAML::Node& root, const std::string& file,
                                       const std::vector<sim::Scenario>& scenarios, const VerificationPlant& plant);

// Probability that a normal (mean, stddev) lands in [min, max].
double normal_mass(double mean, double stddev, double min, double max) noexcept;

}  // namespace rotorforge::spec
