// Both attitude laws tuned on one cost, and the lower shipped (`rotorforge design`).
// The sliding-mode law (43) and the standard backstepping law (attitude_backstepping.hpp)
// share c, rho, integral and the command filter; k, eta and the boundary layer belong to
// the sliding-mode law, k_bs to backstepping. With tuning.compare_laws, the spec's gain list
// is tuned as given and once more with the other law's own gains swapped in, from the same
// start rule, budget, scenarios and cost; the law whose tuned cost is lower ships, and the
// report gives both costs. Why both: the paper argues for the sliding-mode law under
// uncertainty, but on a given vehicle with limited rotors the smooth law can track as well
// for less chattering, and only the cost on the user's own scenarios can tell.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "design/tuning/tuner.hpp"

namespace rotorforge::tuning {

struct LawChoice {
  std::vector<TuningResult> results;  // the spec's gain list first, then the other law's
  std::size_t chosen = 0;             // index into results
  std::string reason;                 // one sentence for the report
  const TuningResult& shipped() const { return results[chosen]; }
  // The result tuned for a law, or nullptr when that law was not tuned.
  const TuningResult* result_for(runs::ControllerKind k) const;
};

// The other law's gain list: k, eta and boundary_layer replaced by k_bs, or k_bs by k and
// eta; the shared gains kept in order.
std::vector<std::string> other_law_parameters(const std::vector<std::string>& parameters);

// Tunes the spec's gain list and, with spec.tuning.compare_laws, the other law's; progress
// gets the law's name ("bsmc" / "backstepping") before each tuning's own progress. Both
// tunings split their evaluations over `group` (tune()).
LawChoice tune_laws(const spec::Spec& spec,
                    const std::function<void(const std::string& law, const TuningProgress&)>& progress = {},
                    const runs::TakeoffObserverGains* observer = nullptr,
                    const verify::ProcessGroup& group = verify::ProcessGroup::single());

}  // namespace rotorforge::tuning
