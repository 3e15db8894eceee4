// The observer selection judges observer.requirements by its own runs of the observer on the
// take-off model (estimation_cost.hpp), stated as the figures `simulate` reports for the
// fault scenarios. This holds only if those runs are the flights: the same observer, flown in
// takeoff-step-fault and takeoff-sine-fault by the closed loop on the full plant, must give
// the same settling times and the same sine RMS error.
#include <gtest/gtest.h>

#include <cmath>

#include "design/lmi/builtin_models.hpp"
#include "design/lmi/design_observer.hpp"
#include "design/observer/estimation_cost.hpp"
#include "design/runs/run_scenario.hpp"
#include "design/spec/spec.hpp"

namespace rotorforge::observer {
namespace {

// The take-off observer in the runtime's row-major arrays, as the design ships it.
runs::TakeoffObserverGains gains_of(const ObserverProblem& p, const Eigen::MatrixXd& L, const Eigen::MatrixXd& gf) {
  runs::TakeoffObserverGains g;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      g.A[i * 2 + j] = p.A(i, j);
      g.C[i * 2 + j] = p.C(i, j);
      g.L[i * 2 + j] = L(i, j);
    }
    g.B[i] = p.B(i, 0);
    g.E[i] = p.E(i, 0);
    g.gamma_f[i] = gf(0, i);
  }
  g.sigma = p.sigma;
  g.law = FaultLaw::kAdaptive;
  return g;
}

TEST(SelectionRuns, AreTheFaultScenariosFlights) {
  // GIVEN the built-in spec and an observer of the selection's grid (decay rate 8, Gamma 1778)
  const spec::Spec s = spec::load_spec_text(spec::builtin_spec_text(), spec::kBuiltinSpecName);
  ObserverProblem p = takeoff_problem();
  p.sample_period = s.controller.sample_period;
  p.objective.decay_rate = 8.0;
  const ObserverDesign d = design_observer(p);
  const Eigen::MatrixXd gf = 1778.28 * d.F;
  const runs::TakeoffObserverGains g = gains_of(p, d.L, gf);
  runs::RunOptions o;
  o.record_trace = false;
  o.observer = &g;
  // WHEN the selection's runs and the scenarios' flights measure it
  EstimationRun run;
  run.duration = 30.0;  // the scenarios' length
  const EstimationResult sine = estimation_result(p, d.L, gf, {"sine", sim::FaultSpec::paper_sine()}, run);
  const EstimationResult steps = estimation_result(p, d.L, gf, {"steps", sim::FaultSpec::paper_steps()}, run);
  const sim::Metrics flown_sine = runs::run_scenario(s, runs::scenario_by_name(s, "takeoff-sine-fault"), o).metrics;
  const sim::Metrics flown_steps = runs::run_scenario(s, runs::scenario_by_name(s, "takeoff-step-fault"), o).metrics;
  // THEN they agree: the sine error to 0.1 % (a fault integrated as a continuous signal
  // instead of held over each step, as the plant holds it, made the runs 10 % optimistic)
  ASSERT_GT(sine.rms_from, 0.0);
  EXPECT_NEAR(sine.rms_from, flown_sine.fault_rms_error, 1e-3 * flown_sine.fault_rms_error);
  // and every step settles at the same sample, to within one control period
  ASSERT_EQ(steps.settling_times.size(), flown_steps.fault_settling_times.size());
  for (std::size_t i = 0; i < steps.settling_times.size(); ++i)
    EXPECT_NEAR(steps.settling_times[i], flown_steps.fault_settling_times[i], 1.5 * p.sample_period) << i;
}

}  // namespace
}  // namespace rotorforge::observer
