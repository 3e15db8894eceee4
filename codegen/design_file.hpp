// design.json: the whole design in one file (STYLE.md, "A design file, then templates").
// `rotorforge generate DESIGN.json` renders the header from it alone. The writer is
// deterministic (fixed key order, numbers printed so that they parse back to the same
// double), and read_design_json(write_design_json(d)) gives d back exactly.
//
// Layout (format "rotorforge-design", version kDesignFormatVersion):
//   format, format_version, tool_version,
//   spec        {file, hash {algorithm: "FNV-1a 64", value: 16 hex digits}}
//   vehicle     {mass, arm_length, thrust_coefficient, drag_torque_coefficient, inertia[3],
//                rotor_inertia, rotational_drag[3], translational_drag[3], gravity}
//   controller  {law, switching, control_filter, sample_period,
//                limits {max_rotor_speed (0: none), max_tilt, min_vertical_acceleration},
//                gains {<name>: {value, default, min, max, min_exclusive, unit, meaning}}}
//   observer    (optional; observer_block.hpp)
//   rotor_observer (optional; rotor_observer_block.hpp)
//   codegen     {namespace, scalar, header}
#pragma once

#include <string>

#include "codegen/design.hpp"

namespace rotorforge::codegen {

constexpr const char* kDesignFormat = "rotorforge-design";
constexpr int kDesignFormatVersion = 7;  // 2: rotor layout, limits and robustness terms; 3: motors;
                                         // 4: the feedforward filter (gain command_filter.feedforward_frequency);
                                         // 5: controller.thrust_scaling; 6: the optional rotor_observer block;
                                         // 7: rotor_observer.Gamma and .selection, observer.selection.objective

std::string write_design_json(const Design& d);

// Strict reader: a missing, mistyped, out-of-range or unknown field is an InputError naming
// the file and the field. Values are checked against the spec key table's bounds.
Design read_design_json(const std::string& text, const std::string& file);

// True when the text looks like a design.json rather than a YAML spec: its first
// non-blank character is '{'.
bool looks_like_design_json(const std::string& text) noexcept;

}  // namespace rotorforge::codegen
