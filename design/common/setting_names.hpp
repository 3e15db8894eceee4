// The names of the controller's settings in specs, design.json and reports, and back: one
// table, so that every file the tool writes or reads spells them the same way.
#pragma once

#include <string>

#include "runtime/controller.hpp"

namespace rotorforge {

const char* law_name(AttitudeLaw law) noexcept;    // sliding_mode | backstepping
const char* switching_name(Switching s) noexcept;  // sign | saturation | tanh
// false when the name is unknown (out is left as it was).
bool parse_law(const std::string& name, AttitudeLaw& out) noexcept;
bool parse_switching(const std::string& name, Switching& out) noexcept;

}  // namespace rotorforge
