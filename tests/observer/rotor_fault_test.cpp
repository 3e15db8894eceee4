// The all-rotor fault observer (design/lmi/rotor_fault_model.hpp, designed by
// design/runs/rotor_observer_design.cpp) and fault-tolerant flight with it
// (design/runs/rotor_fault_controller.hpp) on the built-in spec's vehicle and gains.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "design/lmi/certificate.hpp"
#include "design/lmi/design_observer.hpp"
#include "design/lmi/discrete_certificate.hpp"
#include "design/lmi/rotor_fault_model.hpp"
#include "design/runs/rotor_observer_design.hpp"
#include "design/runs/run_scenario.hpp"
#include "design/spec/spec.hpp"

namespace rotorforge {
namespace {

TEST(RotorFaultObserver, TheDesignForTheSpecsVehicleIsCertifiedForTheSampledObserverThatRuns) {
  // GIVEN the built-in spec's vehicle and its 1 ms sample period
  const spec::Spec s = spec::load_spec("");
  observer::ObserverProblem p = observer::rotor_fault_problem(s.vehicle, runs::kRotorObserverGamma,
                                                              runs::kRotorObserverSigma);
  p.sample_period = s.controller.sample_period;
  // WHEN the observer is designed
  const observer::ObserverDesign d = observer::design_observer(p);
  // THEN the certificate passed on (51), the fast law's condition and the sampled error map
  EXPECT_TRUE(d.certificate.passed) << d.certificate.reason;
  EXPECT_LT(d.certificate.discrete_spectral_radius, 1.0);
  EXPECT_GT(d.objective_value, 0.0);
  // and the eigenvalues, computed here on their own: A - L C decays at least at the certified
  // rate, and the joint state/fault error dynamics of the fast law are stable
  const Eigen::MatrixXd alc = p.A - d.L * p.C;
  EXPECT_LT(alc.eigenvalues().real().maxCoeff(), -0.99 * d.objective_value);
  const Eigen::MatrixXd ac = observer::error_dynamics(p, d.F, d.L);
  EXPECT_LT(ac.eigenvalues().real().maxCoeff(), 0.0);
  // and the model is the one of rotor_fault_model.hpp: E = B, one channel per input
  EXPECT_EQ(p.E, p.B);
  EXPECT_EQ(p.A.rows(), 8);
  EXPECT_EQ(p.E.cols(), 4);
  // and the stored design is that design's gain
  const runs::RotorObserverDesign& stored = runs::rotor_observer_for(s, s.controller.sample_period);
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) EXPECT_DOUBLE_EQ(stored.gains.L[i * 8 + j], d.L(i, j));
}

struct LossRun {
  double rms_position_error;
  sim::InputFaultMetrics faults;
  bool diverged;
};

LossRun fly(const spec::Spec& s, const std::string& scenario) {
  runs::RunOptions ro;
  ro.record_trace = false;
  const sim::SimulationResult r = runs::run_scenario(s, runs::scenario_by_name(s, scenario), ro);
  return {r.metrics.rms_position_error, r.metrics.input_faults, r.metrics.divergence.diverged};
}

TEST(RotorFaultObserver, ALostRotorIsEstimatedOnEveryChannelItReachesAndCompensatedInFlight) {
  // GIVEN the built-in spec (its own gains, clipped rotors at 1924 rad/s) and the paper's helix
  const spec::Spec s = spec::load_spec("");
  const LossRun intact = fly(s, "paper-I");
  // WHEN rotor 1 loses 40 % of its thrust and drag torque at t = 5 s, with and without
  // subtracting the estimates
  const LossRun open = fly(s, "helix-rotor1-loss-40");
  const LossRun ftc = fly(s, "helix-rotor1-loss-40-ftc");
  std::cout << "[ measured ] rms position error: intact " << intact.rms_position_error << " m, rotor 1 at 60 % "
            << open.rms_position_error << " m uncompensated, " << ftc.rms_position_error
            << " m compensated; settling U2 " << ftc.faults.settling_time[1] << " s, U3 "
            << ftc.faults.settling_time[2] << " s, thrust " << ftc.faults.settling_time[3] << " s\n";
  // THEN rotor 1 (on the x axis of Table 1's plus frame) reaches pitch, yaw and thrust, not roll
  ASSERT_TRUE(ftc.faults.present);
  EXPECT_TRUE(std::isnan(ftc.faults.settling_time[0]));
  EXPECT_LT(ftc.faults.max_fault[0], 1e-6 * ftc.faults.max_fault[3]);
  // and each reached channel's estimate settles within 5 % of its fault in 1.5 s
  for (int i = 1; i < 4; ++i) {
    EXPECT_GT(ftc.faults.max_fault[i], 0.0) << "channel " << i + 1;
    EXPECT_LE(ftc.faults.settling_time[i], 1.5) << "channel " << i + 1;
  }
  // and the compensated flight tracks within 2x the intact vehicle's error, the uncompensated
  // one is far off
  ASSERT_FALSE(ftc.diverged);
  EXPECT_LE(ftc.rms_position_error, 2.0 * intact.rms_position_error);
  EXPECT_GT(open.rms_position_error, 5.0 * ftc.rms_position_error);
}

TEST(RotorFaultObserver, WithoutCompensationTheObserverOnlyWatches) {
  // GIVEN the intact helix flown by the plain controller and by the observing one (a loss of
  // 0 % at t = 5 s is no loss, so the observer variant is forced with a tiny loss after the run)
  const spec::Spec s = spec::load_spec("");
  sim::Scenario watched = runs::scenario_by_name(s, "helix-rotor1-loss-20");
  watched.rotor_loss.time = 1e9;  // after the end: the plant stays intact
  runs::RunOptions ro;
  ro.record_trace = true;
  const sim::SimulationResult a = runs::run_scenario(s, runs::scenario_by_name(s, "paper-I"), ro);
  const sim::SimulationResult b = runs::run_scenario(s, watched, ro);
  // THEN the flights are the same to the last bit: estimating changes no command
  EXPECT_EQ(a.metrics.rms_position_error, b.metrics.rms_position_error);
  EXPECT_EQ(a.metrics.max_position_error, b.metrics.max_position_error);
  ASSERT_TRUE(b.metrics.input_faults.present);
}

}  // namespace
}  // namespace rotorforge


namespace rotorforge {
namespace {

TEST(RotorObserverGamma, EachChannelTakesTheLeastNoisyCostThatMeetsTheFlightRequirements) {
  // GIVEN the built-in spec's vehicle, sample period and sensor noise (verification.sensor_noise)
  const spec::Spec s = spec::load_spec("");
  const runs::RotorObserverDesign& d = runs::rotor_observer_for(s, s.controller.sample_period);
  const observer::ObserverSelection& sel = d.selection;
  // THEN every channel has a choice, on the grid, that meets the requirements
  ASSERT_EQ(sel.channel_chosen.size(), 4u);
  ASSERT_EQ(sel.channels.size(), 4u);
  EXPECT_EQ(sel.candidates.size(), 4u * runs::rotor_observer_gammas().size());
  EXPECT_TRUE(sel.requirements_met);
  for (int ch = 0; ch < 4; ++ch) {
    const observer::SelectionCandidate& chosen = sel.candidates[sel.channel_chosen[static_cast<std::size_t>(ch)]];
    EXPECT_EQ(chosen.channel, ch);
    EXPECT_TRUE(chosen.certified && chosen.meets_requirements);
    EXPECT_EQ(d.gamma[static_cast<std::size_t>(ch)], chosen.gamma);
    EXPECT_LE(sel.channels[static_cast<std::size_t>(ch)].step_settling_time, runs::kRotorObserverSettlingTime);
    EXPECT_LE(sel.channels[static_cast<std::size_t>(ch)].sine_error, runs::kRotorObserverSineError);
    const observer::SelectionCandidate* former = nullptr;
    for (const observer::SelectionCandidate& c : sel.candidates) {
      if (c.channel != ch || !c.certified) continue;
      // no candidate of the channel that meets the requirements costs less with the noise
      if (c.meets_requirements) {
        EXPECT_GE(c.noisy_error, chosen.noisy_error) << "channel " << ch + 1 << " Gamma " << c.gamma;
      }
      if (c.gamma == runs::kRotorObserverGamma) former = &c;
    }
    // and the former fixed Gamma = 1000 passes the sensors' noise on several times as strongly
    ASSERT_NE(former, nullptr);
    EXPECT_GT(former->noisy_error, 3.0 * chosen.noisy_error) << "channel " << ch + 1;
    std::cout << "[ measured ] channel " << ch + 1 << ": Gamma " << chosen.gamma << ", RMS error "
              << sel.channels[static_cast<std::size_t>(ch)].noise_free_error << " noise-free, "
              << sel.channels[static_cast<std::size_t>(ch)].noisy_error << " with noise (Gamma 1000: "
              << former->noisy_error << ")\n";
  }
  // AND the shipped design runs Gamma F with those Gammas, certified for the sampled observer
  const observer::ObserverDesign& od = sel.design;
  EXPECT_TRUE(od.certificate.passed) << od.certificate.reason;
  EXPECT_NE(od.certificate.find("discrete_lyapunov"), nullptr);
  const Eigen::MatrixXd gf = od.gamma_f();
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(od.problem.Gamma(i, i), d.gamma[static_cast<std::size_t>(i)]);
    for (int j = 0; j < 8; ++j) EXPECT_EQ(d.gains.gamma_f[static_cast<std::size_t>(i * 8 + j)], gf(i, j));
  }
  std::cout << "[ measured ] per-channel selection: " << sel.candidates.size() << " candidates in " << sel.seconds
            << " s\n";
}

TEST(RotorObserverGamma, AGammaThatMissesTheSineRequirementAlsoMissesTheFlightsSettling) {
  // GIVEN the shipped all-rotor observer and the same observer with Gamma = 100 on every
  // channel, the grid's largest Gamma below the chosen one that fails the sine requirement
  const spec::Spec s = spec::load_spec("");
  const runs::RotorObserverDesign& d = runs::rotor_observer_for(s, s.controller.sample_period);
  const observer::ObserverDesign& od = d.selection.design;
  runs::RotorObserverGains slow = d.gains;
  const Eigen::MatrixXd gf = 100.0 * od.F;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 8; ++j) slow.gamma_f[static_cast<std::size_t>(i * 8 + j)] = gf(i, j);
  runs::RunOptions ro;
  ro.record_trace = false;
  ro.rotor_observer = &slow;
  // WHEN the compensated rotor-1 loss is flown with it
  const sim::SimulationResult r = runs::run_scenario(s, runs::scenario_by_name(s, "helix-rotor1-loss-40-ftc"), ro);
  // THEN a reached channel's estimate leaves its 5 % band for longer than 1.5 s, where the
  // chosen Gammas settle (RotorFaultObserver.ALostRotor...): the requirement is the flight's
  bool slow_channel = false;
  for (int i = 1; i < 4; ++i) slow_channel = slow_channel || !(r.metrics.input_faults.settling_time[static_cast<std::size_t>(i)] <= 1.5);
  EXPECT_TRUE(slow_channel);
  EXPECT_GT(d.gamma[1], 100.0);
}

}  // namespace
}  // namespace rotorforge
