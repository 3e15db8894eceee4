// Named vehicles a spec can start from (`vehicle: {preset: NAME}`, then any key overrides
// the preset's). Each preset gives every physical key of the vehicle block; the sources of
// its values are in docs/vehicles.md and beside each value in vehicle_presets.cpp.
#pragma once

#include <string>
#include <vector>

namespace rotorforge::spec {

struct VehiclePreset {
  std::string name;
  std::string description;  // one line
  std::string yaml;         // the vehicle block's keys, as YAML
};

const std::vector<VehiclePreset>& vehicle_presets();
// nullptr when no preset has the name.
const VehiclePreset* find_vehicle_preset(const std::string& name);
// "paper|crazyflie-2.1|..." for the key table's choices.
std::string vehicle_preset_names();

// The physical keys a spec must give (or take from a preset): without them a design is for
// a vehicle nobody described. `frame` may be replaced by `rotors`.
const std::vector<std::string>& required_vehicle_keys();

}  // namespace rotorforge::spec
