// The observer selection (observer_selection.hpp) as design.json's observer.selection block:
//   {"gamma", "decay_rate", "noise_free_rms_error", "noisy_rms_error", "measurement_noise",
//    "candidates", "certified_candidates", "seconds"}
// read back strictly by codegen/observer_block.cpp.
#pragma once

#include <nlohmann/json.hpp>

#include "design/observer/observer_selection.hpp"

namespace rotorforge::observer {

nlohmann::ordered_json selection_to_json(const ObserverSelection& s);

}  // namespace rotorforge::observer
