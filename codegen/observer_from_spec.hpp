// The observer of a design from the spec's `observer:` block: the LMI layer designs it
// (Theorem 4.1, eq. (51)-(52), accepted only with a passing certificate) and the result is
// copied, matrices and certificate, into the design's observer block.
#pragma once

#include "codegen/design.hpp"
#include "design/lmi/design_observer.hpp"
#include "design/spec/spec.hpp"

namespace rotorforge::codegen {

// The spec's observer problem: its `observer:` block, the built-in take-off models with d_z/m
// of the spec's vehicle (58)-(60).
observer::ObserverProblem observer_problem_of(const spec::Spec& s);

// The LMI layer's design as design.json holds it; the observer runs at sample_period.
ObserverDesign observer_design_block(const observer::ObserverDesign& d, double sample_period);

// Solves the spec's observer block (InputError for a bad block, NoSolution when the LMI is
// infeasible or the certificate fails); nullopt when the spec has no observer block.
std::optional<ObserverDesign> observer_from_spec(const spec::Spec& s);

}  // namespace rotorforge::codegen
