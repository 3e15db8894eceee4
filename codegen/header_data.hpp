// The data the header templates are rendered with, made from a Design: names, formatted
// numbers (literals.hpp) and documentation text; the templates only place it.
#pragma once

#include "codegen/amalgamate.hpp"
#include "codegen/design.hpp"
#include "codegen/json_fields.hpp"
#include "codegen/literals.hpp"
#include "codegen/status_bits.hpp"

namespace rotorforge::codegen {

// For templates/controller_header.hpp.in; `observer_class` is the rendered observer part
// ("" without an observer), `rotor_observer_class` the rendered FaultTolerantController
// ("" without a rotor_observer block).
Json controller_header_data(const Design& d, ScalarType scalar, const Amalgamation& runtime,
                            const std::vector<StatusBit>& status_bits, const std::string& observer_class,
                            const std::string& rotor_observer_class);

// For templates/fault_observer.hpp.in.
Json fault_observer_data(const ObserverDesign& o, ScalarType scalar);

// For templates/fault_tolerant_controller.hpp.in.
Json rotor_observer_data(const RotorObserverBlock& o, ScalarType scalar);

// The include guard of a header: ROTORFORGE_GENERATED_<namespace>_<HEADER NAME>.
std::string include_guard(const std::string& name_space, const std::string& header);

// A number as the header's documentation prints it: the shortest text that reads back as
// the same double.
std::string doc_number(double x);

}  // namespace rotorforge::codegen
