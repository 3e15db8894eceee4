// report.md's section on all-rotor faults: the helix-rotor1-loss scenarios flown with the
// all-rotor fault observer, compensated (-ftc) and not, beside the intact vehicle.
#pragma once

#include <string>
#include <vector>

#include "design/sim/metrics.hpp"

namespace rotorforge::cli {

// Empty when no row has all-rotor fault figures. rows: the verification's runs (every
// scenario, law and plant); the intact reference is paper-I on the same law and plant.
std::string rotor_fault_section(const std::vector<sim::Metrics>& rows);

}  // namespace rotorforge::cli
