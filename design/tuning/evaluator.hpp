// Evaluates candidate points of the decision space: flies every scenario of the set with the
// decoded gains (run_scenario, no trace) and scores the runs (tuning_cost.hpp). The runs of
// one call, for one point or for a batch of finite-difference probes, are independent jobs
// on the thread pool; each writes its own slot, and the slots are combined in scenario order,
// so the numbers are the same bit for bit with any thread count.
//
// Over a process group of R ranks (MPI, design/verify/process_group.hpp) every rank runs the
// same optimiser in lockstep and calls the evaluator with the same points. The jobs of a
// call (points x scenarios, in that order) are split into R contiguous blocks; each rank flies
// its block on its own thread pool, and an all-gather hands every rank all the runs in job
// order, which are then combined as in one process. So the cost, and with it every decision of
// the optimiser, is the same bit for bit on every rank and as one process gives. The ranks also
// compare a fingerprint of the points they were asked for; ranks that disagree (they lost
// lockstep) are stopped. A job failing on one rank stops every rank (MPI_Abort) with its
// message, since the others would wait for its block forever.
#pragma once

#include <vector>

#include "design/runs/run_scenario.hpp"
#include "design/sim/scenario.hpp"
#include "design/spec/spec.hpp"
#include "design/tuning/decision_space.hpp"
#include "design/tuning/thread_pool.hpp"
#include "design/tuning/tuning_cost.hpp"
#include "design/verify/process_group.hpp"

namespace rotorforge::tuning {

struct PointResult {
  double cost = 0;                      // aggregate over the scenarios
  std::vector<ScenarioCost> scenarios;  // in the set's order
  bool stable = false;                  // no run diverged
  double peak_tilt = 0;                 // max over the runs [rad]
  double peak_rotor_speed = 0;          // [rad/s]
};

class Evaluator {
 public:
  // The spec supplies the vehicle, the simulation settings, the switching function and the
  // gains that are not searched. Scenarios with a thrust fault fly with `observer` when one
  // is given (the fault observer of Section IV), as `rotorforge simulate` flies them. The
  // jobs are split over `group` (every rank of it must make the same calls). All
  // references must outlive the evaluator.
  Evaluator(const spec::Spec& spec, const std::vector<sim::Scenario>& scenarios, const DecisionSpace& space,
            const CostSettings& cost, runs::ControllerKind controller, ThreadPool& pool,
            const runs::TakeoffObserverGains* observer = nullptr,
            const verify::ProcessGroup& group = verify::ProcessGroup::single());

  PointResult evaluate(const std::vector<double>& x) const;
  // All points' runs in one parallel batch; results in the points' order.
  std::vector<PointResult> evaluate_batch(const std::vector<std::vector<double>>& xs) const;

  ControllerGains<double> gains(const std::vector<double>& x) const { return space_.decode(x, spec_.controller.gains); }
  std::size_t scenario_count() const noexcept { return scenarios_.size(); }
  // Simulations run so far (every scenario of every point, on all ranks together).
  long simulations() const noexcept { return simulations_; }
  const verify::ProcessGroup& group() const noexcept { return group_; }

 private:
  const spec::Spec& spec_;
  const std::vector<sim::Scenario>& scenarios_;
  const DecisionSpace& space_;
  CostSettings cost_;
  runs::RunOptions run_options_, observed_options_;
  ThreadPool& pool_;
  const verify::ProcessGroup& group_;
  mutable long simulations_ = 0;
};

}  // namespace rotorforge::tuning
