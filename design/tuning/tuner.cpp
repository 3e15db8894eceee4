#include "design/tuning/tuner.hpp"

#include <chrono>
#include <cmath>

#include "design/common/errors.hpp"
#include "design/common/setting_names.hpp"
#include "design/model/authority.hpp"
#include "design/tuning/ipopt_refinement.hpp"
#include "design/tuning/scenario_set.hpp"
#include "design/tuning/start_gains.hpp"
#include "design/tuning/thread_pool.hpp"

namespace rotorforge::tuning {

namespace {

using Clock = std::chrono::steady_clock;

// What the loader cannot see: the key table bounds each value, but a TuningSettings may
// also come from code or from command-line overrides.
void check_settings(const spec::TuningSettings& t, const std::string& file) {
  if (t.budget < 1) throw InputError(file, t.line, "tuning.budget", "needs at least one evaluation");
  if (t.threads < 0) throw InputError(file, t.line, "tuning.threads", "must be 0 (one per core) or more");
  if (t.monte_carlo < 0) throw InputError(file, t.line, "tuning.monte_carlo", "must be 0 or more");
  if (t.ipopt_iterations < 0) throw InputError(file, t.line, "tuning.ipopt_iterations", "must be 0 or more");
  if (t.ipopt && !(t.peak_tilt_limit > 0 && t.peak_tilt_limit < M_PI / 2))
    throw InputError(file, t.line, "tuning.peak_tilt_limit", "must lie in (0, pi/2) rad");
  if (!(t.peak_rotor_speed_limit >= 0) || !std::isfinite(t.peak_rotor_speed_limit))
    throw InputError(file, t.line, "tuning.peak_rotor_speed_limit", "must be 0 (none) or a positive speed");
  check_plan({t.global_algorithm, t.local_algorithm, t.global_fraction, t.seed}, file, t.line);
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

[[noreturn]] void throw_no_stable_point(const PointResult& start, long evaluations) {
  std::string why = "every one of the " + std::to_string(evaluations) +
                    " evaluated gain sets let at least one scenario diverge";
  for (const ScenarioCost& c : start.scenarios)
    if (c.diverged) {
      why += " (at the start gains: " + c.scenario + " at t = " + std::to_string(c.divergence_time) + " s, " +
             c.divergence_reason + ")";
      break;
    }
  throw NoSolution("tuning", why + "; widen or move tuning.bounds, or check the scenarios");
}

// Step 5: Ipopt from res.x on the smoothed cost; its answer replaces res.x and res.final
// only when, flown as it ships (the spec's switching, the unsmoothed cost), it is feasible
// and lower.
void refine(TuningResult& res, const Evaluator& ev, const Evaluator& smoothed, const DecisionSpace& space,
            const spec::TuningSettings& t, const std::function<void()>& on_iteration) {
  IpoptOutcome& ip = res.ipopt;
  const RefinementSettings rs{t.ipopt_iterations, t.peak_tilt_limit, t.peak_rotor_speed_limit};
  const RefinementReport rr = refine_with_ipopt(smoothed, space, res.x, rs, [&](int, double) { on_iteration(); });
  ip.ran = true;
  ip.status = rr.status;
  ip.iterations = rr.iterations;
  ip.smoothed_start_cost = rr.start_cost;
  ip.smoothed_final_cost = rr.final_cost;
  ip.point_evaluations = rr.point_evaluations;
  ip.gradient_evaluations = rr.gradient_evaluations;
  const PointResult check = ev.evaluate(rr.x);
  ip.cost_after = check.cost;
  ip.peak_tilt = check.peak_tilt;
  ip.peak_rotor_speed = check.peak_rotor_speed;
  ip.feasible = check.stable && check.peak_tilt <= t.peak_tilt_limit &&
                (t.peak_rotor_speed_limit <= 0 || check.peak_rotor_speed <= t.peak_rotor_speed_limit);
  ip.accepted = ip.feasible && check.cost < res.final.cost;
  if (ip.accepted) {
    ip.improvement = res.final.cost - check.cost;
    ip.relative_improvement = res.final.cost > 0 ? ip.improvement / res.final.cost : 0.0;
    res.x = rr.x;
    res.final = check;
  }
}

}  // namespace

bool symmetric_in_xy(const spec::Spec& spec) {
  const VehicleParams<double>& v = spec.vehicle;
  auto same = [](double a, double b) { return std::fabs(a - b) <= 1e-9 * (std::fabs(a) + std::fabs(b)); };
  const model::Authority a =
      model::authority(v, spec.controller.max_rotor_speed, spec.controller.min_rotor_speed);
  return same(v.inertia[0], v.inertia[1]) && same(v.rotational_drag[0], v.rotational_drag[1]) &&
         same(v.translational_drag[0], v.translational_drag[1]) && same(a.torque[0], a.torque[1]);
}

std::array<double, 3> chattering_scale(const spec::Spec& spec) {
  const model::Authority a =
      model::authority(spec.vehicle, spec.controller.max_rotor_speed, spec.controller.min_rotor_speed);
  std::array<double, 3> s{};
  for (int i = 0; i < 3; ++i) s[i] = a.torque[i] > 0 && std::isfinite(a.torque[i]) ? a.torque[i] : 1.0;
  return s;
}

runs::ControllerKind controller_for(const DecisionSpace& space, const std::string& file, int line) {
  const bool backstepping = space.has("k_bs");
  const bool smc = space.has("k") || space.has("boundary_layer");
  if (backstepping && smc)
    throw InputError(file, line, "tuning.parameters",
                     "k_bs belongs to the standard backstepping law and k, boundary_layer to the sliding-mode "
                     "law; tune the gains of one law at a time");
  return backstepping ? runs::ControllerKind::kBackstepping : runs::ControllerKind::kBsmc;
}

bool needs_observer(const spec::Spec& spec) {
  for (const std::string& name : spec.tuning.scenarios)
    if (const sim::Scenario* s = sim::find_scenario(spec.scenarios, name))
      if (s->fault.kind != sim::FaultSpec::Kind::kNone) return true;
  return false;
}

TuningResult tune(const spec::Spec& given, const std::function<void(const TuningProgress&)>& progress,
                  const runs::TakeoffObserverGains* observer, const verify::ProcessGroup& group) {
  const Clock::time_point t0 = Clock::now();
  // tuning.start: rule replaces the spec's gains by the pole-placement rule's
  // (start_gains.hpp) as the start point and as the values of the gains not searched.
  spec::Spec spec = given;
  const bool from_rule = given.tuning.start == "rule";
  if (from_rule) spec.controller.gains = start_gains(given).gains;
  const spec::TuningSettings& t = spec.tuning;
  check_settings(t, spec.file);
  const bool tie_xy = t.tie_xy == "true" || (t.tie_xy == "auto" && symmetric_in_xy(spec));
  const DecisionSpace space(t, spec.file, tie_xy);
  CostSettings cost = cost_settings(t, spec.file);
  cost.authority = chattering_scale(spec);
  if (cost.yaw_length == 0) cost.yaw_length = spec.vehicle.arm_length;

  TuningResult res;
  res.tie_xy = tie_xy;
  res.start_from_rule = from_rule;
  res.entries = space.entries();
  res.controller = controller_for(space, spec.file, t.line);
  res.scenarios = tuning_scenarios(spec);
  res.budget = t.budget;
  res.seed = t.seed;

  ThreadPool pool(t.threads);
  res.threads = pool.size();
  res.ranks = group.size();
  const Evaluator ev(spec, res.scenarios, space, cost, res.controller, pool, observer, group);

  // The smoothed cost of the refinement: the spec's law with sign replaced by tanh.
  spec::Spec smooth_spec = spec;
  if (smooth_spec.controller.switching == Switching::kSign) smooth_spec.controller.switching = Switching::kTanh;
  const Evaluator smoothed(smooth_spec, res.scenarios, space, cost, res.controller, pool, observer, group);
  const bool use_ipopt = t.ipopt && t.ipopt_iterations > 0;

  // Progress: the remaining time is estimated from the time per simulation so far and the
  // simulations still planned (the budget, and per Ipopt iteration one gradient of up to
  // 2n probes and a few line-search points).
  const double S = static_cast<double>(res.scenarios.size());
  const double planned = S * (static_cast<double>(t.budget) +
                              (use_ipopt ? t.ipopt_iterations * (2.0 * static_cast<double>(space.size()) + 3) : 0.0));
  bool refining = false;
  auto report = [&](const TrackedObjective& o) {
    if (!progress) return;
    TuningProgress p;
    p.stage = refining ? "ipopt" : o.stage();
    p.evaluations = o.evaluations();
    p.budget = t.budget;
    p.best_cost = o.best() ? o.best()->result.cost : NAN;
    p.elapsed_s = seconds_since(t0);
    const double done = static_cast<double>(ev.simulations() + smoothed.simulations());
    p.remaining_s = done > 0 ? std::max(0.0, p.elapsed_s / done * (planned - done)) : 0.0;
    progress(p);
  };
  TrackedObjective objective(ev, t.budget, [&] { report(objective); });

  // The start point: the spec's gains, clamped into the bounds.
  res.start_gains = spec.controller.gains;
  res.start_x = space.encode(spec.controller.gains);
  for (std::size_t i = 0; i < space.size(); ++i) {
    const DecisionEntry& e = space.entries()[i];
    const double g = gain_entry(spec.controller.gains, e.gain, e.index);
    res.start_clamped = res.start_clamped || g < e.min || g > e.max;
  }
  objective.begin_stage("start", 1);
  res.start = objective.evaluate(res.start_x);

  const NloptPlan plan{t.global_algorithm, t.local_algorithm, t.global_fraction, t.seed};
  res.stages = run_nlopt_stages(objective, space, res.start_x, plan);
  res.evaluations = objective.evaluations();
  res.history = objective.history();

  const EvaluatedPoint* best = objective.best_stable();
  if (!best) throw_no_stable_point(res.start, objective.evaluations());
  res.x = best->x;
  res.final = best->result;

  res.ipopt.switching = switching_name(smooth_spec.controller.switching);
  res.ipopt.cost_before = res.final.cost;
  if (!use_ipopt) {
    res.ipopt.skipped_because = !t.ipopt ? "tuning.ipopt is false" : "tuning.ipopt_iterations is 0";
  } else {
    refining = true;
    refine(res, ev, smoothed, space, t, [&] { report(objective); });
  }
  res.gains = ev.gains(res.x);
  res.simulations = ev.simulations() + smoothed.simulations();
  res.wall_time_s = seconds_since(t0);
  return res;
}

}  // namespace rotorforge::tuning
