// The constrained refinement of NLopt's answer with Ipopt (interior point, limited-memory
// quasi-Newton Hessian):
//   minimise    the cost, with a smooth switching function (sat or tanh, never sign)
//   subject to  peak tilt of every scenario     <= tuning.peak_tilt_limit
//               peak rotor speed of every one   <= tuning.peak_rotor_speed_limit (when > 0)
//               the decision vector inside its log-space bounds
// Gradients and constraint Jacobians come from central finite differences
// (finite_differences.hpp), each a batch of parallel simulations. Ipopt is limited to
// tuning.ipopt_iterations iterations and prints nothing (print_level 0, sb yes). Whether its
// answer is kept is the caller's decision (feasible and lower in the unsmoothed cost).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "design/tuning/decision_space.hpp"
#include "design/tuning/evaluator.hpp"

namespace rotorforge::tuning {

struct RefinementSettings {
  int iterations = 8;
  double peak_tilt_limit = 0.8;          // [rad]
  double peak_rotor_speed_limit = 0.0;   // [rad/s], 0: no constraint
};

struct RefinementReport {
  std::string status;           // Ipopt's ApplicationReturnStatus by name
  int iterations = 0;
  std::vector<double> x;        // Ipopt's answer (inside the bounds)
  double start_cost = 0;        // smoothed cost at the start point
  double final_cost = 0;        // smoothed cost at Ipopt's answer
  long point_evaluations = 0;   // points Ipopt asked for
  long gradient_evaluations = 0;
};

// on_iteration(iteration, smoothed cost) after every Ipopt iteration (may be empty).
RefinementReport refine_with_ipopt(const Evaluator& smoothed, const DecisionSpace& space,
                                   const std::vector<double>& x0, const RefinementSettings& settings,
                                   const std::function<void(int, double)>& on_iteration);

}  // namespace rotorforge::tuning
