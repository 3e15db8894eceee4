// What is tuned is what ships: the generated double header and the runtime controller with
// the same gains give bit-identical commands at every step of closed-loop runs, and so do
// the generated and the runtime fault observers; the float header tracks within a bound.
#include <cstring>

#include <gtest/gtest.h>

#include "codegen/generate.hpp"
#include "codegen/observer_from_spec.hpp"
#include "design/runs/run_scenario.hpp"
#include "design/sim/simulator.hpp"
#include "paper_double.hpp"
#include "paper_float.hpp"
#include "runtime/controller.hpp"
#include "runtime/fault_observer.hpp"
#include "examples/sil_flight/in_the_loop.hpp"

namespace rotorforge::testing {
namespace {

const spec::Spec& paper_spec() {
  static const spec::Spec s = spec::load_spec(ROTORFORGE_SOURCE_DIR "/examples/paper.yaml");
  return s;
}

bool same_command(const paper_double::Command& g, const Command<double>& r) {
  return std::memcmp(g.u, r.u, sizeof g.u) == 0 &&
         std::memcmp(g.rotor_speed_squared, r.rotor_speed_squared, sizeof g.rotor_speed_squared) == 0 &&
         g.status == r.status;
}

// Flies the generated controller and runs the runtime one in lockstep on the same inputs.
struct Lockstep {
  paper_double::Controller generated;
  Controller<double> runtime;
  long steps = 0;
  long mismatches = 0;

  explicit Lockstep(const ControllerConfig<double>& c) : runtime(c) {}
  Command<double> update(const double (&x)[12], const Reference<double>& r) {
    const paper_double::Command g = generated.update(x, rotorforge::reference_cast<paper_double::Reference>(r));
    const Command<double> rt = runtime.update(x, r);
    ++steps;
    if (!same_command(g, rt)) ++mismatches;
    return in_the_loop::to_simulator(g);
  }
};

void expect_bit_identical_run(const std::string& scenario) {
  // GIVEN the paper spec's design as the runtime runs it, and the header generated from it
  const spec::Spec& s = paper_spec();
  const sim::Scenario& sc = runs::scenario_by_name(s, scenario);
  ASSERT_FALSE(sc.control_filter);  // the header bakes the spec's setting: off
  Lockstep both(s.controller_config(AttitudeLaw::kSlidingMode, false));
  EXPECT_EQ(paper_double::Controller::kSamplePeriod, s.controller.sample_period);
  // WHEN the generated controller flies the scenario in closed loop
  const sim::SimulationResult r = sim::simulate(sc, s.vehicle, both, runs::simulation_options(s, runs::RunOptions{}));
  // THEN every command of the run is bit-identical to the runtime's
  EXPECT_FALSE(r.metrics.divergence.diverged) << r.metrics.divergence.reason;
  EXPECT_EQ(both.steps, std::lround(sc.duration / s.controller.sample_period) + 1);
  EXPECT_EQ(both.mismatches, 0) << "of " << both.steps << " steps";
}

TEST(Equivalence, DoubleHeaderIsBitIdenticalToTheRuntimeOnPaperII) { expect_bit_identical_run("paper-II"); }

TEST(Equivalence, DoubleHeaderIsBitIdenticalToTheRuntimeOnPaperIII) { expect_bit_identical_run("paper-III"); }

// The float header's RMS position error on paper-II stays within 0.1 mm of the double
// header's (measured: 1.6e-7 m, see docs/codegen.md).
constexpr double kFloatRmsBound = 1e-4;

TEST(Equivalence, FloatHeaderTracksPaperIIWithinTheBoundOfTheDoubleHeader) {
  const spec::Spec& s = paper_spec();
  const sim::Scenario& sc = runs::scenario_by_name(s, "paper-II");
  const sim::SimulationOptions so = runs::simulation_options(s, runs::RunOptions{});
  in_the_loop::Flown<paper_double::Controller, paper_double::Reference, double> d;
  in_the_loop::Flown<paper_float::Controller, paper_float::Reference, float> f;
  const sim::SimulationResult rd = sim::simulate(sc, s.vehicle, d, so);
  const sim::SimulationResult rf = sim::simulate(sc, s.vehicle, f, so);
  ASSERT_FALSE(rf.metrics.divergence.diverged) << rf.metrics.divergence.reason;
  std::printf("paper-II RMS position error: double %.6g m, float %.6g m, difference %.3g m\n",
              rd.metrics.rms_position_error, rf.metrics.rms_position_error,
              rf.metrics.rms_position_error - rd.metrics.rms_position_error);
  EXPECT_NEAR(rf.metrics.rms_position_error, rd.metrics.rms_position_error, kFloatRmsBound);
}

// The generated FaultObserver against the runtime one configured from the same LMI design,
// fed the take-off measurements of a closed-loop climb with the step fault of Fig. 9.
struct ObserverLockstep {
  paper_double::Controller ctrl;
  paper_double::FaultObserver generated;
  FaultObserver<double, 2, 1, 2, 1> runtime;
  double gravity = 0.0;
  long steps = 0, mismatches = 0;

  Command<double> update(const double (&x)[12], const Reference<double>& r) {
    const paper_double::Command c = ctrl.update(x, rotorforge::reference_cast<paper_double::Reference>(r));
    const double y[2] = {x[kZ], x[kDZ]};
    const double u[1] = {c.u[3] - gravity};  // (58): u = U4 - g
    generated.update(y, u);
    runtime.update(y, u);
    ++steps;
    if (std::memcmp(generated.fault_estimate(), runtime.fault_estimate(), sizeof(double)) != 0 ||
        std::memcmp(generated.state_estimate(), runtime.state_estimate(), 2 * sizeof(double)) != 0)
      ++mismatches;
    return in_the_loop::to_simulator(c);
  }
  double fault_estimate() const { return generated.fault_estimate()[0]; }
};

TEST(Equivalence, GeneratedFaultObserverIsBitIdenticalToTheRuntimeOne) {
  const spec::Spec& s = paper_spec();
  const std::optional<codegen::ObserverDesign> o = codegen::observer_from_spec(s);
  ASSERT_TRUE(o.has_value());
  ObserverLockstep both;
  both.gravity = s.vehicle.gravity;
  ASSERT_TRUE(both.runtime.configure(o->A.data.data(), o->B.data.data(), o->C.data.data(), o->E.data.data(),
                                     o->L.data.data(), o->GammaF.data.data(), o->sigma, o->sample_period,
                                     o->law == "fast" ? FaultLaw::kFast : FaultLaw::kAdaptive));
  const sim::Scenario& sc = runs::scenario_by_name(s, "climb-step-fault");
  const sim::SimulationResult r = sim::simulate(sc, s.vehicle, both, runs::simulation_options(s, runs::RunOptions{}));
  EXPECT_GT(both.steps, 1000);
  EXPECT_EQ(both.mismatches, 0) << "of " << both.steps << " steps";
  EXPECT_TRUE(r.metrics.has_fault_estimate);
}

}  // namespace
}  // namespace rotorforge::testing
