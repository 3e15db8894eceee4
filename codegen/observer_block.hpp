// The `observer` block of design.json: the fault-estimation observer of Section IV with its
// matrices (44), (51), (52), learning rate (49) and the LMI layer's certificate. Present only
// when the design has an observer; the header then has a FaultObserver class.
#pragma once

#include "codegen/design.hpp"
#include "codegen/json_fields.hpp"

namespace rotorforge::codegen {

Json observer_to_json(const ObserverDesign& o);

// Strict: every field present, matrices rectangular with the sizes (44)-(52) imply
// (A n x n, B n x m, C p x n, E n x r, P n x n, Y n x p, F r x p, L n x p, Gamma r x r,
// GammaF r x p and equal to Gamma F),
// the certificate an object with a boolean `passed`; `selection`, when present, an object with
// the chosen gamma (equal to Gamma when r = 1), decay_rate, the LMI objective (feasibility or
// min_gain), the two RMS errors, the
// measurement noise (p numbers), the candidate counts and the seconds. `path` is the block's
// field name.
ObserverDesign observer_from_json(const Json& block, const JsonFields& in, const std::string& path);

Json matrix_to_json(const Matrix& m);
Matrix matrix_from_json(const Json& v, const JsonFields& in, const std::string& field);

// The fields both observer blocks (this one and rotor_observer) share, read and checked
// alike: `law` (adaptive or fast), `sigma` > 0, `sample_period` > 0.
struct ObserverLawFields {
  std::string law;
  double sigma = 0.0, sample_period = 0.0;
};
ObserverLawFields observer_law_from_json(const Json& block, const JsonFields& in, const std::string& path);

// The parts both blocks' `selection` share, checked alike: the optional `requirements`
// ({step_settling_time, sine_rms_error}, each > 0) and the counters `candidates`,
// `certified_candidates` (>= 0). `path` is the selection's.
void check_selection_common(const Json& selection, const JsonFields& in, const std::string& path);

}  // namespace rotorforge::codegen
