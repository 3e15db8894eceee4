// The controller gains as design.json names them: the spec key below `controller.` (so the
// key table's metadata applies), the member of the runtime ControllerGains<T> it fills, and
// its size. One list, used by the design builder, the design.json reader and writer and the
// header's configuration code, so the three cannot disagree.
#pragma once

#include <string>
#include <vector>

#include "runtime/gains.hpp"

namespace rotorforge::codegen {

struct GainField {
  std::string name;    // "c", "command_filter.frequency": the spec key controller.<name>
  std::string member;  // "c", "filter_frequency": the member of ControllerGains<T>
  int size;            // 1 for a scalar gain
  double* (*values)(ControllerGains<double>&);  // the first of its `size` entries
  std::string key_path() const { return "controller." + name; }
};

const std::vector<GainField>& gain_fields();

}  // namespace rotorforge::codegen
