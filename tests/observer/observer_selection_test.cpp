// Observer selection by simulated estimation cost (design/observer/observer_selection.hpp):
// only certified designs are chosen, the cost picks the best of them, and the grid shows the
// trade-off it is made for (a higher Gamma tracks better and amplifies the noise more).
#include <gtest/gtest.h>

#include <cmath>

#include "design/common/errors.hpp"
#include "design/lmi/builtin_models.hpp"
#include "design/observer/estimation_cost.hpp"
#include "design/observer/observer_selection.hpp"

namespace rotorforge::observer {
namespace {

ObserverProblem selection_takeoff() {
  ObserverProblem p = takeoff_problem();
  p.sample_period = 1e-3;  // the built-in spec's controller period
  return p;
}

TEST(ObserverSelection, ChoosesTheCheapestCertifiedCandidate) {
  // GIVEN the take-off model with the default measurement noise
  SelectionOptions o;
  o.gammas = {10.0, 100.0, 1000.0};
  o.decay_rates = {0.5, 2.0};
  // WHEN Gamma and the decay rate are selected
  const ObserverSelection s = select_observer(selection_takeoff(), o);
  // THEN every (Gamma, decay rate, LMI objective) was tried, the chosen one is certified, and
  // no certified one costs less
  ASSERT_EQ(s.candidates.size(), 12u);
  EXPECT_TRUE(s.best().certified);
  for (const SelectionCandidate& c : s.candidates)
    if (c.certified) {
      EXPECT_GE(c.noisy_error, s.best().noisy_error) << c.gamma << " " << c.decay_rate;
    }
  // AND the design carries the chosen numbers and passes its certificate, checked again here
  EXPECT_DOUBLE_EQ(s.design.problem.Gamma(0, 0), s.best().gamma);
  EXPECT_DOUBLE_EQ(s.design.problem.objective.decay_rate, s.best().decay_rate);
  const Certificate again =
      certify(s.design.problem, ObserverGains{s.design.P, s.design.Y, s.design.F, s.design.L}, s.design.objective_value);
  EXPECT_TRUE(again.passed) << again.first_failure << ": " << again.reason;
  EXPECT_NE(again.find("discrete_error_stable"), nullptr);
  // AND the noise costs accuracy at the chosen point
  EXPECT_LT(s.best().noise_free_error, s.best().noisy_error);
}

TEST(ObserverSelection, HigherGammaTracksBetterAndAmplifiesTheNoise) {
  SelectionOptions o;
  o.gammas = {10.0, 100.0, 1000.0, 10000.0};
  o.decay_rates = {8.0};
  o.objectives = {ObjectiveKind::feasibility};
  const ObserverSelection s = select_observer(selection_takeoff(), o);
  for (std::size_t i = 1; i < s.candidates.size(); ++i) {
    const SelectionCandidate &lo = s.candidates[i - 1], &hi = s.candidates[i];
    ASSERT_TRUE(lo.certified && hi.certified);
    EXPECT_LT(hi.noise_free_error, lo.noise_free_error) << hi.gamma;
    EXPECT_GT(hi.noise_error, lo.noise_error) << hi.gamma;
  }
  // The trade-off is real at the default noise: neither end of the grid is chosen.
  EXPECT_GT(s.best().gamma, 10.0);
  EXPECT_LT(s.best().gamma, 10000.0);
}

TEST(ObserverSelection, WithoutNoiseTheNoiseTermVanishes) {
  ObserverProblem p = selection_takeoff();
  p.measurement_noise.setZero();
  SelectionOptions o;
  o.gammas = {100.0};
  o.decay_rates = {1.0};
  const ObserverSelection s = select_observer(p, o);
  EXPECT_EQ(s.best().noise_error, 0.0);
  EXPECT_EQ(s.best().noisy_error, s.best().noise_free_error);
}

TEST(ObserverSelection, RefusesOtherSizesAndReportsAnUncertifiableGrid) {
  ObserverProblem p = selection_takeoff();
  p.A = Eigen::MatrixXd::Identity(3, 3);
  EXPECT_THROW(select_observer(p), InputError);
  // A model whose fault the outputs cannot see (rank(C E) = 0 < rank(E), so E^T P = F C has
  // no solution with P > 0): no candidate is certified, and the selection says so instead of
  // choosing one.
  ObserverProblem blind = selection_takeoff();
  blind.C(1, 1) = 0.0;
  SelectionOptions o;
  o.gammas = {100.0, 1000.0};
  o.decay_rates = {4.0};
  EXPECT_THROW(select_observer(blind, o), NoSolution);
}

TEST(EstimationCost, SineErrorFallsWithGammaAsTheIssueMeasured) {
  // Law (49) at decay rate 0.5 and Gamma = 1000 tracks 1.5 sin t to a few 1e-3 (issue 15's
  // independent check); at Gamma = 10 it misses most of the sine.
  ObserverProblem p = selection_takeoff();
  p.objective.kind = ObjectiveKind::feasibility;
  p.objective.decay_rate = 0.5;
  const ObserverDesign d = design_observer(p);
  FaultSignal sine{"sine", sim::FaultSpec::paper_sine()};
  EstimationRun run;
  const double slow = estimation_rms(p, d.L, 10.0 * d.F, sine, run);
  const double fast = estimation_rms(p, d.L, 1000.0 * d.F, sine, run);
  EXPECT_LT(fast, 0.01);
  EXPECT_GT(slow, 20.0 * fast);
}


TEST(ObserverSelection, RequirementsMoveTheChoiceToTheCheapestCandidateThatMeetsThem) {
  // GIVEN the part of the default grid around the built-in design's choices, with the
  // default noise, once without and once with the requirements of the built-in spec (steps
  // settle within 1 s, 1.5 sin t to 5e-3 RMS)
  SelectionOptions o;
  o.gammas = {316.2, 1000.0, 1778.3, 3162.3};
  o.decay_rates = {4.0, 8.0, 16.0};
  const ObserverSelection free = select_observer(selection_takeoff(), o);
  ObserverProblem p = selection_takeoff();
  p.requirements.step_settling_time = 1.0;
  p.requirements.sine_rms_error = 5e-3;
  const ObserverSelection s = select_observer(p, o);
  // THEN the unconstrained least cost misses the sine requirement (the trade-off under noise)
  EXPECT_GT(free.best().sine_error, 5e-3);
  EXPECT_TRUE(free.requirements_met);  // nothing was required of it
  // AND the constrained choice meets both, is certified, and is the least noisy cost of all
  // the candidates that meet them, at a price in noise against the free choice
  ASSERT_TRUE(s.requirements_met);
  const SelectionCandidate& b = s.best();
  EXPECT_TRUE(b.certified && b.meets_requirements);
  EXPECT_LE(b.step_settling_time, 1.0);
  EXPECT_LE(b.sine_error, 5e-3);
  for (const SelectionCandidate& c : s.candidates) {
    if (c.meets_requirements) {
      EXPECT_GE(c.noisy_error, b.noisy_error) << c.gamma << " " << c.decay_rate;
    }
    // The flag says what the figures say.
    if (c.certified) {
      EXPECT_EQ(c.meets_requirements, c.step_settling_time <= 1.0 && c.sine_error <= 5e-3);
    }
  }
  EXPECT_GT(b.noisy_error, free.best().noisy_error);
}

TEST(ObserverSelection, UnreachableRequirementsAreReportedNotHidden) {
  // A sine error no candidate reaches: the least cost of all is chosen and the selection
  // says that the requirements are not met.
  ObserverProblem p = selection_takeoff();
  p.requirements.sine_rms_error = 1e-9;
  SelectionOptions o;
  o.gammas = {100.0, 1000.0};
  o.decay_rates = {4.0};
  const ObserverSelection s = select_observer(p, o);
  EXPECT_FALSE(s.requirements_met);
  for (const SelectionCandidate& c : s.candidates) {
    EXPECT_FALSE(c.meets_requirements);
    if (c.certified) {
      EXPECT_GE(c.noisy_error, s.best().noisy_error);
    }
  }
}

TEST(EstimationCost, SettlingTimesFollowTheScenarioMetricsDefinition) {
  // A fast design settles every step of Fig. 9's schedule well within a second; a slow one
  // (Gamma 10) does not within the 7 s of the first step (NaN: never).
  ObserverProblem p = selection_takeoff();
  p.objective.kind = ObjectiveKind::feasibility;
  p.objective.decay_rate = 8.0;
  const ObserverDesign d = design_observer(p);
  const FaultSignal steps{"steps", sim::FaultSpec::paper_steps()};
  EstimationRun run;
  const EstimationResult fast = estimation_result(p, d.L, 3000.0 * d.F, steps, run);
  ASSERT_EQ(fast.settling_times.size(), sim::FaultSpec::paper_steps().step_times().size());
  for (const double t : fast.settling_times) {
    EXPECT_GT(t, 0.0);
    EXPECT_LT(t, 1.0);
  }
  EXPECT_NEAR(fast.rms, estimation_rms(p, d.L, 3000.0 * d.F, steps, run), 0.0);
  const EstimationResult slow = estimation_result(p, d.L, 1e-3 * d.F, steps, run);
  EXPECT_TRUE(std::isnan(slow.settling_times.front()));
}

TEST(ObserverSelection, TheMinGainObjectiveIsAGridDimensionWithASmallerGain) {
  // GIVEN a part of the grid around the built-in design's choice, with both LMI objectives
  SelectionOptions o;
  o.gammas = {1000.0, 1778.3};
  o.decay_rates = {4.0, 16.0};
  ObserverProblem p = selection_takeoff();
  p.requirements.step_settling_time = 1.0;
  p.requirements.sine_rms_error = 5e-3;
  // WHEN the selection runs
  const ObserverSelection s = select_observer(p, o);
  // THEN every (decay rate, objective, Gamma) is a candidate, in that order
  ASSERT_EQ(s.candidates.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(s.candidates[i].objective, (i / 2) % 2 ? ObjectiveKind::min_gain : ObjectiveKind::feasibility) << i;
    ASSERT_TRUE(s.candidates[i].certified) << i << ": " << s.candidates[i].rejected;
  }
  // AND at each decay rate the min-gain solution has a gain no larger than the feasibility one's
  // (it minimises a bound on ||L||), and the same Gamma with it passes on less noise
  for (std::size_t a = 0; a < 2; ++a) {
    const SelectionCandidate &any = s.candidates[4 * a], &min = s.candidates[4 * a + 2];
    EXPECT_EQ(any.gamma, min.gamma);
    EXPECT_LE(min.gain_norm, any.gain_norm * (1.0 + 1e-6)) << any.decay_rate;
  }
  // AND the chosen one is the least noisy cost of those that meet the requirements, whichever
  // objective it has; the design carries that objective
  for (const SelectionCandidate& c : s.candidates)
    if (c.meets_requirements) {
      EXPECT_GE(c.noisy_error, s.best().noisy_error);
    }
  EXPECT_EQ(s.design.problem.objective.kind, s.best().objective);
  const Certificate again =
      certify(s.design.problem, ObserverGains{s.design.P, s.design.Y, s.design.F, s.design.L}, s.design.objective_value);
  EXPECT_TRUE(again.passed) << again.first_failure << ": " << again.reason;
}

TEST(ObserverSelection, PerChannelGammasOnTheTakeoffModelAreTheGridsChoice) {
  // One channel: the per-channel search at the take-off problem's own LMI objective is the
  // grid over Gamma alone, and its choice is the least cost of that grid.
  ObserverProblem p = selection_takeoff();
  p.Gamma = Eigen::MatrixXd::Constant(1, 1, 10.0);
  SelectionOptions o;
  o.gammas = {10.0, 100.0, 1000.0};
  const ObserverSelection s = select_channel_gammas(p, o);
  ASSERT_EQ(s.channels.size(), 1u);
  ASSERT_EQ(s.candidates.size(), 3u);
  for (const SelectionCandidate& c : s.candidates) {
    EXPECT_TRUE(c.certified);
    EXPECT_GE(c.noisy_error, s.channels[0].noisy_error);
  }
  EXPECT_EQ(s.design.problem.Gamma(0, 0), s.channels[0].gamma);
  // Other sizes are refused, naming the observer.
  ObserverProblem q = selection_takeoff();
  q.A = Eigen::MatrixXd::Identity(3, 3);
  EXPECT_THROW(select_channel_gammas(q, o), InputError);
}

TEST(EstimationCost, ANoisyRunIsTheNoiseFreeRunPlusTheNoiseAlone) {
  // The linearity the selection's cost uses: f^ - f of a noisy run equals, sample by sample,
  // the noise-free run's plus the error of the noise alone.
  ObserverProblem p = selection_takeoff();
  p.objective.kind = ObjectiveKind::feasibility;
  p.objective.decay_rate = 4.0;
  const ObserverDesign d = design_observer(p);
  const FaultSignal steps{"steps", sim::FaultSpec::paper_steps()};
  const FaultSignal none{"none", sim::FaultSpec{}};
  EstimationRun noisy{25.0, true, 1, 0, true}, clean{25.0, false, 1, 0, true};
  const EstimationResult a = estimation_result(p, d.L, 1000.0 * d.F, steps, noisy);
  const EstimationResult b = estimation_result(p, d.L, 1000.0 * d.F, steps, clean);
  const EstimationResult n = estimation_result(p, d.L, 1000.0 * d.F, none, noisy);
  ASSERT_EQ(a.errors.size(), b.errors.size());
  ASSERT_EQ(a.errors.size(), n.errors.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < a.errors.size(); ++k) worst = std::max(worst, std::fabs(a.errors[k] - b.errors[k] - n.errors[k]));
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(n.rms, 1e-3);
}

}  // namespace
}  // namespace rotorforge::observer
