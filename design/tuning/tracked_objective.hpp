// The objective the optimizers call: evaluates a point (Evaluator), counts the evaluations
// against the budget, remembers every evaluated point (a point asked for again, such as the
// start point a global algorithm re-samples, is answered from memory and not counted),
// keeps the history (evaluation, cost, best cost) and the best point, overall and among the
// stable ones, and reports progress after each evaluation.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "design/tuning/evaluator.hpp"

namespace rotorforge::tuning {

struct HistoryRow {
  long evaluation = 0;
  double cost = 0;
  double best_cost = 0;
  std::string stage;
};

struct EvaluatedPoint {
  std::vector<double> x;
  PointResult result;
};

class TrackedObjective {
 public:
  // on_evaluation is called after every new evaluation (may be empty).
  TrackedObjective(const Evaluator& evaluator, long budget, std::function<void()> on_evaluation);

  // Starts a stage that may spend at most `limit` new evaluations (and no more than what is
  // left of the budget).
  void begin_stage(const std::string& name, long limit);
  // True when the stage's allowance or the budget is spent.
  bool stage_spent() const noexcept;

  // The cost at x; a new point is simulated and counted. Call only when !stage_spent() or
  // for a point already evaluated.
  const PointResult& evaluate(const std::vector<double>& x);
  bool known(const std::vector<double>& x) const { return cache_.count(x) != 0; }

  long evaluations() const noexcept { return evaluations_; }
  long stage_evaluations() const noexcept { return evaluations_ - stage_start_; }
  long budget() const noexcept { return budget_; }
  const std::string& stage() const noexcept { return stage_; }
  const std::vector<HistoryRow>& history() const noexcept { return history_; }
  // nullptr before the first evaluation / while no stable point was seen.
  const EvaluatedPoint* best() const noexcept { return has_best_ ? &best_ : nullptr; }
  const EvaluatedPoint* best_stable() const noexcept { return has_best_stable_ ? &best_stable_ : nullptr; }

 private:
  const Evaluator& evaluator_;
  long budget_;
  std::function<void()> on_evaluation_;
  std::map<std::vector<double>, PointResult> cache_;
  std::vector<HistoryRow> history_;
  std::string stage_;
  long stage_start_ = 0, stage_limit_ = 0, evaluations_ = 0;
  EvaluatedPoint best_, best_stable_;
  bool has_best_ = false, has_best_stable_ = false;
};

}  // namespace rotorforge::tuning
