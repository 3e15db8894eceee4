// The cost the tuner minimises, per scenario run and over the scenario set.
//
// Per run (metrics over the spec's window, design/sim/metrics.hpp). Tracking comes first;
// the other terms are normalised so that their weights mean the same on every vehicle:
//   tracking    ISE = int(|e_p|^2 + e_psi^2) dt, or ITAE = int t (|e_p| + |e_psi|) dt
//   chattering  lambda * sum_i TV(U_i) / (N A_i), i = 1..3, lambda = tuning.chattering_weight:
//               the total variation of each torque input over the window's N control
//               steps, relative to the axis' torque authority A_i (the largest |U_i| the
//               rotors give at hover, design/tuning/authority.hpp). It is the mean swing
//               per step as a share of full scale: a sign law that switches every step
//               scores 2 k_i / A_i, a smooth law almost 0, whatever the vehicle.
//   saturation  tuning.saturation_weight * (share of control steps after the start-up
//               transient, simulation.transient, whose Omega_i^2 request left the rotors'
//               range): a design that needs the impossible in flight is no design, so the
//               default weight makes 1 % of such steps cost more than a centimetre of
//               RMS error.
//   tilt        P * ((max_tilt - tilt_limit) / (pi/2 - tilt_limit))^2 above the limit:
//               zero at the limit, rising smoothly to the divergence penalty P at the
//               singular attitude of (2b) and (42), where a run diverges anyway
// A diverged run costs P * (2 - t_div / T) instead (T the scenario's duration): always more
// than P, and more the earlier it diverged, so an optimizer standing among unstable gains
// still sees which way is "less unstable".
//
// Over the set: the mean, the worst, or their sum (tuning.aggregate).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "design/sim/metrics.hpp"
#include "design/spec/spec.hpp"

namespace rotorforge::tuning {

enum class TrackingTerm { kIse, kItae };
enum class Aggregate { kMean, kWorst, kMeanPlusWorst };

struct CostSettings {
  TrackingTerm tracking = TrackingTerm::kIse;
  Aggregate aggregate = Aggregate::kMean;
  double chattering_weight = 1e-3;
  double yaw_length = 0.2;  // l [m]: yaw error weighs as the arc it moves a rotor through
  double saturation_weight = 1.0;
  std::array<double, 3> authority = {1, 1, 1};  // A_i [rad/s^2] of the chattering term
  double tilt_limit = 0.8;
  double divergence_penalty = 1e4;
};

// From the spec's tuning block; InputError naming tuning.cost / tuning.aggregate for an
// unknown name.
CostSettings cost_settings(const spec::TuningSettings& t, const std::string& file);
const char* to_string(Aggregate a) noexcept;
const char* to_string(TrackingTerm t) noexcept;

struct ScenarioCost {
  std::string scenario;
  double cost = 0;  // the sum of the terms below, or the divergence cost
  double tracking = 0, chattering = 0, saturation = 0, tilt = 0;
  bool diverged = false;
  double divergence_time = 0;  // [s], when diverged
  std::string divergence_reason;
  double max_tilt = 0;         // [rad]
  double max_rotor_speed = 0;  // [rad/s]
};

// The cost of one run of `duration` seconds. `disturbed`: the scenario flies process noise
// (scenario III and the Monte Carlo draws based on it); its rotor requests beyond the limits
// do not count (see tuning_cost.cpp).
ScenarioCost scenario_cost(const sim::Metrics& m, double duration, const CostSettings& s, bool disturbed = false);

// A ScenarioCost as doubles and back, lossless: every number keeps its bits (NaN and
// infinities included), a flag is 0 or 1, a string its length and then one byte per double.
// The ranks of a process group hand their runs to each other this way (evaluator.cpp).
void pack_scenario_cost(const ScenarioCost& c, std::vector<double>& out);
// Reads the ScenarioCost packed at in[at] and moves `at` past it; std::runtime_error when
// the values end early or do not hold a packed ScenarioCost.
ScenarioCost unpack_scenario_cost(const std::vector<double>& in, std::size_t& at);

// The aggregate of the runs' costs (in their order; the sum is taken in that order so the
// value does not depend on which thread finished first).
double aggregate_cost(const std::vector<ScenarioCost>& runs, Aggregate a);

}  // namespace rotorforge::tuning
