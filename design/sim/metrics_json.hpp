// metrics.json (ARCHITECTURE.md: scenario, controller, rms_position_error,
// max_position_error, rms_yaw_error, final_position_error, diverged, window, and more).
#pragma once

#include <nlohmann/json.hpp>

#include "design/sim/metrics.hpp"

namespace rotorforge::sim {

nlohmann::json to_json(const Metrics& m);

}  // namespace rotorforge::sim
