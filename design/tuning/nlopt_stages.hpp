// The NLopt part of the tuning: a global stage over the whole box (tuning.global_algorithm:
// crs2 = GN_CRS2_LM, isres = GN_ISRES, mlsl = G_MLSL_LDS with local searches, direct =
// GN_DIRECT_L) with tuning.global_fraction of the budget, then a local polish
// (tuning.local_algorithm: bobyqa = LN_BOBYQA, sbplx = LN_SBPLX) from the best point found,
// with what is left. NLopt's random generator is seeded from tuning.seed (nlopt::srand)
// before each stage, so the stages repeat exactly.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "design/tuning/decision_space.hpp"
#include "design/tuning/tracked_objective.hpp"

namespace rotorforge::tuning {

struct NloptPlan {
  std::string global_algorithm = "crs2";  // crs2|isres|mlsl|direct|none
  std::string local_algorithm = "bobyqa"; // bobyqa|sbplx|none
  double global_fraction = 0.6;
  std::uint64_t seed = 1;
};

struct StageReport {
  std::string stage;        // "global" or "local"
  std::string algorithm;    // the spec's name: "crs2"
  std::string nlopt_name;   // NLopt's: "GN_CRS2_LM"
  std::string stop_reason;  // NLopt's result by name ("MAXEVAL_REACHED"), or why it did not run
  long evaluations = 0;     // new evaluations spent by the stage
  double best_cost = 0;     // best cost known when the stage ended
};

// InputError naming tuning.global_algorithm / tuning.local_algorithm / tuning.global_fraction
// for values NLopt cannot run.
void check_plan(const NloptPlan& plan, const std::string& file, int line);

// Runs the stages from x0 (already evaluated by the caller, or not). The objective's
// budget bounds both stages together.
std::vector<StageReport> run_nlopt_stages(TrackedObjective& objective, const DecisionSpace& space,
                                          const std::vector<double>& x0, const NloptPlan& plan);

}  // namespace rotorforge::tuning
