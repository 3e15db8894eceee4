// The observer selection (observer_selection.hpp) as design.json's observer.selection block:
//   {"gamma", "decay_rate", "objective", "noise_free_rms_error", "noisy_rms_error",
//    "measurement_noise", "candidates", "certified_candidates", "seconds", ...}
// read back strictly by codegen/observer_block.cpp; and the per-channel selection of the
// all-rotor observer (select_channel_gammas) as rotor_observer.selection:
//   {"channels": [{"gamma", "noise_free_rms_error", "noisy_rms_error", "noise_rms_error",
//    "step_settling_time", "meets_requirements"} per channel], "measurement_noise",
//    "noise_sample_time", "requirements", "requirements_met", "candidates",
//    "certified_candidates"} (no wall time: design.json's bytes repeat)
// read back by codegen/rotor_observer_block.cpp.
#pragma once

#include <nlohmann/json.hpp>

#include "design/observer/observer_selection.hpp"

namespace rotorforge::observer {

nlohmann::ordered_json selection_to_json(const ObserverSelection& s);
nlohmann::ordered_json channel_selection_to_json(const ObserverSelection& s);

}  // namespace rotorforge::observer
