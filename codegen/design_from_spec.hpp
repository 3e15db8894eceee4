// A Design from a loaded spec: the vehicle, settings and codegen block as the spec gives
// them, the gains given (the spec's own for `rotorforge generate SPEC`, the tuned ones for
// `rotorforge design`), and every gain's metadata from the key table.
#pragma once

#include "codegen/design.hpp"
#include "design/spec/spec.hpp"

namespace rotorforge::codegen {

Design design_from_spec(const spec::Spec& s, const ControllerGains<double>& gains,
                        AttitudeLaw law = AttitudeLaw::kSlidingMode);

// The gains' metadata from the key table, one entry per gain_fields() entry.
std::vector<GainMetadata> gain_metadata_from_key_table();

}  // namespace rotorforge::codegen
