#include "design/tuning/nlopt_stages.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <nlopt.hpp>

#include "design/common/errors.hpp"

namespace rotorforge::tuning {

namespace {

bool global_algorithm(const std::string& name, nlopt::algorithm& a) {
  if (name == "crs2") a = nlopt::GN_CRS2_LM;
  else if (name == "isres") a = nlopt::GN_ISRES;
  else if (name == "mlsl") a = nlopt::G_MLSL_LDS;
  else if (name == "direct") a = nlopt::GN_DIRECT_L;
  else return false;
  return true;
}

bool local_algorithm(const std::string& name, nlopt::algorithm& a) {
  if (name == "bobyqa") a = nlopt::LN_BOBYQA;
  else if (name == "sbplx") a = nlopt::LN_SBPLX;
  else return false;
  return true;
}

// Where NLopt calls back: counts through the tracked objective and stops NLopt (instead of
// letting an exception cross its C code) when the stage's allowance is spent or the
// evaluation failed; the failure is rethrown once NLopt has returned.
struct Callback {
  TrackedObjective* objective;
  nlopt::opt* opt;
  std::exception_ptr error;
  bool over_budget = false;
};

double call(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  Callback& cb = *static_cast<Callback*>(data);
  if (!cb.objective->known(x) && cb.objective->stage_spent()) {
    cb.over_budget = true;
    cb.opt->force_stop();
    return HUGE_VAL;
  }
  try {
    return cb.objective->evaluate(x).cost;
  } catch (...) {
    cb.error = std::current_exception();
    cb.opt->force_stop();
    return HUGE_VAL;
  }
}

std::string result_name(nlopt::result r) { return nlopt_result_to_string(static_cast<nlopt_result>(r)); }

// Runs opt from x; returns NLopt's stop reason by name.
std::string optimize(nlopt::opt& opt, TrackedObjective& objective, std::vector<double> x) {
  Callback cb{&objective, &opt, nullptr, false};
  opt.set_min_objective(call, &cb);
  double f = 0;
  std::string reason;
  try {
    reason = result_name(opt.optimize(x, f));
  } catch (const nlopt::forced_stop&) {
    reason = cb.over_budget ? "MAXEVAL_REACHED" : "FORCED_STOP";
  } catch (const nlopt::roundoff_limited&) {
    reason = "ROUNDOFF_LIMITED";
  } catch (const std::exception& e) {
    if (!cb.error) reason = std::string("FAILURE: ") + e.what();
  }
  if (cb.error) std::rethrow_exception(cb.error);
  return reason;
}

// A population for the population-based methods that the stage can afford to evolve:
// NLopt's default is 10 (n + 1) for CRS2 and 20 (n + 1) for ISRES, which a budget of a few
// hundred evaluations would spend on the initial sample alone. A quarter of the stage's
// evaluations, never fewer than n + 2 points (CRS2 needs n + 1).
unsigned population(nlopt::algorithm a, std::size_t n, long evaluations) {
  const long nlopt_default = (a == nlopt::GN_ISRES ? 20L : 10L) * static_cast<long>(n + 1);
  return static_cast<unsigned>(std::max(static_cast<long>(n) + 2, std::min(nlopt_default, evaluations / 4)));
}

const EvaluatedPoint* start_of_polish(const TrackedObjective& objective) {
  return objective.best_stable() ? objective.best_stable() : objective.best();
}

}  // namespace

void check_plan(const NloptPlan& plan, const std::string& file, int line) {
  nlopt::algorithm a;
  if (plan.global_algorithm != "none" && !global_algorithm(plan.global_algorithm, a))
    throw InputError(file, line, "tuning.global_algorithm",
                     "`" + plan.global_algorithm + "` is not one of crs2|isres|mlsl|direct|none");
  if (plan.local_algorithm != "none" && !local_algorithm(plan.local_algorithm, a))
    throw InputError(file, line, "tuning.local_algorithm", "`" + plan.local_algorithm + "` is not one of bobyqa|sbplx|none");
  if (!(plan.global_fraction >= 0 && plan.global_fraction <= 1))
    throw InputError(file, line, "tuning.global_fraction", "must lie in [0, 1]");
}

std::vector<StageReport> run_nlopt_stages(TrackedObjective& objective, const DecisionSpace& space,
                                          const std::vector<double>& x0, const NloptPlan& plan) {
  const std::size_t n = space.size();
  const std::vector<double> lb = space.lower(), ub = space.upper();
  std::vector<StageReport> reports;
  const bool have_global = plan.global_algorithm != "none", have_local = plan.local_algorithm != "none";
  const long total = objective.budget();

  if (have_global) {
    StageReport r;
    r.stage = "global";
    r.algorithm = plan.global_algorithm;
    nlopt::algorithm a = nlopt::GN_CRS2_LM;
    global_algorithm(plan.global_algorithm, a);
    r.nlopt_name = nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(a));
    const long allowance = have_local ? static_cast<long>(std::floor(plan.global_fraction * static_cast<double>(total)))
                                      : total;
    objective.begin_stage("global", allowance);
    const long evals = std::max(0L, std::min(allowance, total - objective.evaluations()));
    if (evals < 1) {
      r.stop_reason = "NO_BUDGET";
    } else {
      nlopt::opt opt(a, static_cast<unsigned>(n));
      opt.set_lower_bounds(lb);
      opt.set_upper_bounds(ub);
      opt.set_maxeval(static_cast<int>(evals));
      if (a == nlopt::GN_CRS2_LM || a == nlopt::GN_ISRES) opt.set_population(population(a, n, evals));
      if (a == nlopt::G_MLSL_LDS) {
        // The local searches of MLSL: the polish algorithm (BOBYQA when there is none),
        // stopped early enough that several starts fit into the stage.
        nlopt::algorithm la = nlopt::LN_BOBYQA;
        if (have_local) local_algorithm(plan.local_algorithm, la);
        nlopt::opt local(la, static_cast<unsigned>(n));
        local.set_xtol_rel(1e-3);
        local.set_maxeval(static_cast<int>(std::max(3L * static_cast<long>(n) + 3, evals / 4)));
        opt.set_local_optimizer(local);
      }
      nlopt::srand(static_cast<unsigned long>(plan.seed));
      r.stop_reason = optimize(opt, objective, x0);
    }
    r.evaluations = objective.stage_evaluations();
    r.best_cost = objective.best() ? objective.best()->result.cost : NAN;
    reports.push_back(r);
  }

  if (have_local) {
    StageReport r;
    r.stage = "local";
    r.algorithm = plan.local_algorithm;
    nlopt::algorithm a = nlopt::LN_BOBYQA;
    local_algorithm(plan.local_algorithm, a);
    r.nlopt_name = nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(a));
    objective.begin_stage("local", total);
    const long evals = total - objective.evaluations();
    if (evals < 1) {
      r.stop_reason = "NO_BUDGET";
    } else {
      const EvaluatedPoint* from = start_of_polish(objective);
      const std::vector<double> start = from ? from->x : x0;
      nlopt::opt opt(a, static_cast<unsigned>(n));
      opt.set_lower_bounds(lb);
      opt.set_upper_bounds(ub);
      opt.set_maxeval(static_cast<int>(evals));
      // A polish: first steps of 5 % of each log-range (a relative change of about 20 % for
      // the table's ranges), stopping once steps fall below 0.1 % relative.
      std::vector<double> step(n);
      for (std::size_t i = 0; i < n; ++i) step[i] = 0.05 * (ub[i] - lb[i]);
      opt.set_initial_step(step);
      opt.set_xtol_abs(1e-3);
      nlopt::srand(static_cast<unsigned long>(plan.seed));
      r.stop_reason = optimize(opt, objective, start);
    }
    r.evaluations = objective.stage_evaluations();
    r.best_cost = objective.best() ? objective.best()->result.cost : NAN;
    reports.push_back(r);
  }
  return reports;
}

}  // namespace rotorforge::tuning
