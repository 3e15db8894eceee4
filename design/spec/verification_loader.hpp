// The spec's `verification:` block (keys and bounds already checked against the key table)
// into VerificationSettings, with what the table cannot check: each distribution has the
// fields its kind needs and no others, min < max, a truncated normal keeps a usable share of
// its mass, a scale factor stays positive, the scenarios exist. InputError names the file,
// line and key.
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "design/sim/scenario.hpp"
#include "design/spec/verification_settings.hpp"

namespace rotorforge::spec {

VerificationSettings load_verification(const YAML::Node& root, const std::string& file,
                                       const std::vector<sim::Scenario>& scenarios);

// Probability that a normal (mean, stddev) lands in [min, max].
double normal_mass(double mean, double stddev, double min, double max) noexcept;

}  // namespace rotorforge::spec
