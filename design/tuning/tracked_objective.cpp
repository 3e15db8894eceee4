#include "design/tuning/tracked_objective.hpp"

#include <algorithm>

namespace rotorforge::tuning {

TrackedObjective::TrackedObjective(const Evaluator& evaluator, long budget, std::function<void()> on_evaluation)
    : evaluator_(evaluator), budget_(budget), on_evaluation_(std::move(on_evaluation)) {}

void TrackedObjective::begin_stage(const std::string& name, long limit) {
  stage_ = name;
  stage_start_ = evaluations_;
  stage_limit_ = std::max(0L, std::min(limit, budget_ - evaluations_));
}

bool TrackedObjective::stage_spent() const noexcept {
  return evaluations_ - stage_start_ >= stage_limit_ || evaluations_ >= budget_;
}

const PointResult& TrackedObjective::evaluate(const std::vector<double>& x) {
  auto it = cache_.find(x);
  if (it != cache_.end()) return it->second;
  it = cache_.emplace(x, evaluator_.evaluate(x)).first;
  const PointResult& r = it->second;
  ++evaluations_;
  // Strictly lower replaces, so among equal costs the first point found is kept.
  if (!has_best_ || r.cost < best_.result.cost) {
    best_ = {x, r};
    has_best_ = true;
  }
  if (r.stable && (!has_best_stable_ || r.cost < best_stable_.result.cost)) {
    best_stable_ = {x, r};
    has_best_stable_ = true;
  }
  history_.push_back({evaluations_, r.cost, best_.result.cost, stage_});
  if (on_evaluation_) on_evaluation_();
  return r;
}

}  // namespace rotorforge::tuning
