// Gain auto-tuning (`rotorforge tune`): minimise the simulated tracking cost of the
// controller of Section III over the tuning scenarios.
//   1. the decision vector (decision_space.hpp) and the scenario set (scenario_set.hpp)
//   2. the cost at the spec's gains (the start point; one evaluation of the budget)
//   3. NLopt: global stage, then local polish (nlopt_stages.hpp), within tuning.budget
//   4. the answer: the best evaluated point whose runs all stayed bounded
//      (NoSolution("tuning") when there is none)
//   5. Ipopt: constrained refinement (ipopt_refinement.hpp), kept only when its answer is
//      feasible and lower in the cost the shipped controller has (the spec's switching)
// Which law flies follows from the gains searched: k_bs belongs to the standard
// backstepping law, k and boundary_layer to the sliding-mode law (43); the other gains are
// shared. Searching gains of both is an InputError.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "design/runs/run_scenario.hpp"
#include "design/spec/spec.hpp"
#include "design/tuning/decision_space.hpp"
#include "design/tuning/evaluator.hpp"
#include "design/tuning/nlopt_stages.hpp"
#include "design/tuning/tracked_objective.hpp"

namespace rotorforge::tuning {

struct TuningProgress {
  std::string stage;       // "start", "global", "local", "ipopt"
  long evaluations = 0;    // cost evaluations so far (NLopt stages and start)
  long budget = 0;
  double best_cost = 0;
  double elapsed_s = 0;
  double remaining_s = 0;  // estimate, from the time per simulation so far
};

struct IpoptOutcome {
  bool ran = false;
  std::string skipped_because;  // when !ran
  std::string status;           // Ipopt's return status by name
  int iterations = 0;
  std::string switching;        // the switching function of the smoothed cost
  std::string gradient = "central differences, step 0.01 in log(gain)";
  double smoothed_start_cost = 0, smoothed_final_cost = 0;
  long point_evaluations = 0, gradient_evaluations = 0;
  // Ipopt's answer judged with the unsmoothed cost.
  bool feasible = false;
  double cost_before = 0, cost_after = 0;
  double peak_tilt = 0, peak_rotor_speed = 0;
  bool accepted = false;
  double improvement = 0;           // cost_before - cost_after when accepted, else 0
  double relative_improvement = 0;  // improvement / cost_before
};

struct TuningResult {
  std::vector<DecisionEntry> entries;
  runs::ControllerKind controller = runs::ControllerKind::kBsmc;
  ControllerGains<double> start_gains{}, gains{};
  std::vector<double> start_x, x;
  bool start_clamped = false;  // some start gain lay outside its bounds
  std::vector<sim::Scenario> scenarios;
  PointResult start, final;
  long evaluations = 0, budget = 0, simulations = 0;
  std::vector<StageReport> stages;
  IpoptOutcome ipopt;
  std::vector<HistoryRow> history;
  std::uint64_t seed = 0;
  bool tie_xy = false;  // the y-channel gains were tied to the x-channel ones
  bool start_from_rule = false;  // start gains from the pole-placement rule (tuning.start: rule)
  int threads = 0;  // per rank
  int ranks = 1;    // processes the evaluations were split over (not in gains.json: the result is the same)
  double wall_time_s = 0;
};

// Tunes the gains of spec (spec.tuning says how). InputError for invalid settings (naming
// the key), NoSolution("tuning") when no evaluated point kept every run bounded. Scenarios
// with a thrust fault fly with `observer` when given (see needs_observer). Under a process
// group of several ranks, every rank calls tune() with the same arguments and runs the same
// optimiser path; each evaluation's simulations are split over the ranks (evaluator.hpp),
// and every rank returns the same result, equal bit for bit to one process's (the wall
// time aside). `progress` may differ between ranks (the first rank alone prints).
TuningResult tune(const spec::Spec& spec, const std::function<void(const TuningProgress&)>& progress = {},
                  const runs::TakeoffObserverGains* observer = nullptr,
                  const verify::ProcessGroup& group = verify::ProcessGroup::single());

// A_1..A_3 of the chattering term (tuning_cost.hpp): the vehicle's torque authority at hover
// (design/model/authority.hpp), 1 for an axis without a finite one.
std::array<double, 3> chattering_scale(const spec::Spec& spec);

// True when the vehicle is the same in x and y (inertia, drag, torque authority): its x/y
// gains are then tied under tuning.tie_xy: auto.
bool symmetric_in_xy(const spec::Spec& spec);

// True when a scenario of the tuning set has a thrust fault, so that the caller should
// design the fault observer and pass it to tune().
bool needs_observer(const spec::Spec& spec);

// The law the searched gains belong to; InputError naming tuning.parameters for a mix.
runs::ControllerKind controller_for(const DecisionSpace& space, const std::string& file, int line);

}  // namespace rotorforge::tuning
