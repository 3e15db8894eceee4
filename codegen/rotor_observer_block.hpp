// The `rotor_observer` block of design.json: the all-rotor fault observer
// (design/lmi/rotor_fault_model.hpp) that `rotorforge design` designed for the vehicle and
// the sample period, with the figures of its certificate. Present only when the design
// carries it; the header then has a FaultTolerantController class (docs/observer.md).
//
// Layout: law (fast | adaptive), sigma [1/s], sample_period [s], A 8 x 8, B 8 x 4, C 8 x 8,
// E 8 x 4, L 8 x 8, GammaF 4 x 8 (row-major lists of rows, the runtime's
// FaultObserver<8, 4, 8, 4> arrays), Gamma (4 learning rates, one per fault channel: Gamma =
// diag, GammaF = Gamma F), certificate {decay_rate [1/s], spectral_radius}, and optionally
// selection (how the Gammas were chosen, design/observer/selection_json.hpp).
#pragma once

#include <string>

#include "codegen/design.hpp"
#include "codegen/json_fields.hpp"

namespace rotorforge::codegen {

Json rotor_observer_to_json(const RotorObserverBlock& o);

// Strict: every field present (selection optional) and no other, the law known, sigma and
// sample_period positive, each matrix of its size with finite entries, four positive
// Gammas, the certified decay rate positive and the discrete spectral radius in [0, 1); a
// selection's per-channel gamma equal to Gamma. `path` is the block's field name.
RotorObserverBlock rotor_observer_from_json(const Json& block, const JsonFields& in, const std::string& path);

// What is wrong with a block before it is written into a header (sizes, finite numbers, the
// law, positive sigma and sample period, the certificate's figures): the field's name and
// why; an empty field when nothing is. The generator's own check, since a block need not
// have come from a file.
struct BlockProblem {
  std::string field, what;
};
BlockProblem rotor_observer_problem(const RotorObserverBlock& o);

}  // namespace rotorforge::codegen
