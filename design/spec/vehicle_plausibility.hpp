// Unit slips in a vehicle, caught by what they would mean physically (on load, exit 2):
//   - thrust-to-weight below 1: the rotors at vehicle.max_rotor_speed cannot lift the
//     vehicle (mass in grams, or a speed limit far too low);
//   - thrust-to-weight above 20: no multirotor has that; a speed limit in rpm is 9.55 times
//     too large in rad/s, so T/W comes out about 91 times too large;
//   - Jz / (m l^2) below 0.01: the four motors alone, at the rotors' distance l, give more
//     yaw inertia than that (an arm in mm, or an inertia in g cm^2).
// The message names the key, the value and what it implies.
#pragma once

#include <optional>
#include <string>

#include "runtime/vehicle.hpp"

namespace rotorforge::spec {

struct VehicleProblem {
  std::string key;      // "vehicle.mass"
  std::string message;  // what the value implies
};

// max_rotor_speed [rad/s], 0: no limit (no thrust-to-weight check).
std::optional<VehicleProblem> vehicle_implausibility(const VehicleParams<double>& v, double max_rotor_speed);

}  // namespace rotorforge::spec
