// The `verification:` part of the key table (key_table.hpp) and its parameter table.
#pragma once

#include <vector>

#include "design/spec/key_table.hpp"
#include "design/spec/verification_settings.hpp"

namespace rotorforge::spec {

void add_verification_keys(std::vector<KeyInfo>& t);

}  // namespace rotorforge::spec
