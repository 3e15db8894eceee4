// A campaign's drawn motor time constant (verification.parameters.motor_time_constant) reaches
// each draw's plant and only the plant: a large lag degrades a fast design, a fixed lag flies
// exactly as a spec whose vehicle has that lag, 0 means rotors without lag, the campaign keeps
// the plant's own lag when it draws none, report.md lists the lag flown, and a lag without
// rotor speeds to act on is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "design/cli/campaign_report.hpp"
#include "design/common/errors.hpp"
#include "design/runs/run_scenario.hpp"
#include "design/spec/spec.hpp"
#include "design/verify/campaign.hpp"
#include "design/verify/campaign_output.hpp"
#include "verify_test_spec.hpp"

namespace rotorforge::verify {
namespace {

using testing::nominal_campaign;
using testing::replace_once;
using testing::short_campaign_spec;
using testing::with_vehicle_lag;

const spec::Distribution& lag_of(const spec::Spec& s) {
  return s.verification.parameter(spec::VerificationParameter::kMotorTimeConstant);
}

std::vector<DrawResult> fly(const spec::Spec& s, long draws) {
  CampaignSetup setup;
  setup.spec = &s;
  setup.seed = s.verification.seed;
  return run_draws(setup, 0, draws, 1);
}

// The campaign's outcome of a scenario against `simulate`'s metrics of the same flight.
void expect_same_outcome(const ScenarioOutcome& a, const ScenarioOutcome& b, const std::string& what) {
  EXPECT_EQ(a.rms_position_error, b.rms_position_error) << what;
  EXPECT_EQ(a.max_position_error, b.max_position_error) << what;
  EXPECT_EQ(a.final_position_error, b.final_position_error) << what;
  EXPECT_EQ(a.saturation_after_transient, b.saturation_after_transient) << what;
  EXPECT_EQ(a.max_tilt, b.max_tilt) << what;
  EXPECT_EQ(a.max_rotor_speed, b.max_rotor_speed) << what;
  EXPECT_EQ(a.diverged, b.diverged) << what;
  EXPECT_EQ(a.divergence_time, b.divergence_time) << what;
}

ScenarioOutcome simulated(const spec::Spec& s, const std::string& scenario) {
  runs::RunOptions ro;
  ro.controller = runs::ControllerKind::kBsmc;
  ro.plant = s.plant;
  ro.record_trace = false;
  return outcome_of(runs::run_scenario(s, runs::scenario_by_name(s, scenario), ro).metrics);
}

TEST(CampaignMotorLag, LeftOutTheCampaignKeepsThePlantsOwnLag) {
  // GIVEN no motor_time_constant in the block
  // THEN clipped rotors without an identified lag draw up to 20 ms (the built-in campaign),
  const spec::Distribution builtin = lag_of(spec::load_spec(""));
  EXPECT_EQ(builtin.kind, spec::Distribution::Kind::kUniform);
  EXPECT_EQ(builtin.min, 0.0);
  EXPECT_EQ(builtin.max, 0.02);
  // a vehicle with a lag keeps it, and a plant that cannot or must not lag gets none.
  const std::string base = short_campaign_spec("  draws: 2\n");
  const spec::Distribution own = lag_of(spec::load_spec_text(with_vehicle_lag(base, "0.03"), "a.yaml"));
  EXPECT_EQ(own.kind, spec::Distribution::Kind::kFixed);
  EXPECT_EQ(own.value, 0.03);
  const std::string ideal = replace_once(base, "  actuators: clipped", "  actuators: ideal");
  EXPECT_EQ(lag_of(spec::load_spec_text(ideal, "b.yaml")).value, 0.0);
  EXPECT_EQ(lag_of(spec::load_spec_text(ideal, "b.yaml")).kind, spec::Distribution::Kind::kFixed);
  const std::string off = replace_once(with_vehicle_lag(base, "0.03"), "  actuators: clipped",
                                       "  actuators: clipped\n  motor_lag: off");
  EXPECT_EQ(lag_of(spec::load_spec_text(off, "c.yaml")).kind, spec::Distribution::Kind::kFixed);
  EXPECT_EQ(lag_of(spec::load_spec_text(off, "c.yaml")).value, 0.0);
}

TEST(CampaignMotorLag, ADrawnLagReachesThePlantAndDegradesAFastDesign) {
  // GIVEN the paper design (attitude bandwidth about 12 rad/s) and the same draws of every
  // other parameter (each parameter has its own stream)
  const spec::Spec none = spec::load_spec_text(
      short_campaign_spec("  draws: 4\n  seed: 3\n  parameters:\n"
                          "    motor_time_constant: {distribution: fixed, value: 0}\n"),
      "none.yaml");
  const spec::Spec slow = spec::load_spec_text(
      short_campaign_spec("  draws: 4\n  seed: 3\n  parameters:\n"
                          "    motor_time_constant: {distribution: fixed, value: 0.2}\n"),
      "slow.yaml");
  // WHEN the rotors lag by 0.2 s, a pole at 5 rad/s inside the attitude loop
  const std::vector<DrawResult> a = fly(none, 4), b = fly(slow, 4);
  ASSERT_EQ(a.size(), 4u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].parameters.mass_scale, b[k].parameters.mass_scale);
    EXPECT_EQ(b[k].parameters.motor_time_constant, 0.2);
    // THEN every draw that flew without lag diverges with it (measured: without lag RMS
    // errors of 0.95 to 1.06 m over the short flight's [1, 3] s window, the start transient,
    // and a largest tilt of 0.10 rad; with 0.2 s all four draws diverge)
    for (const ScenarioOutcome& o : a[k].scenarios) {
      EXPECT_FALSE(o.diverged) << "draw " << k;
      EXPECT_LT(o.max_tilt, 0.2) << "draw " << k;
    }
    EXPECT_TRUE(b[k].failures & kFailDiverged) << "draw " << k << ": " << failure_text(b[k].failures);
  }
}

TEST(CampaignMotorLag, EachDrawFliesTheLagItsStreamDrew) {
  const std::string head = "  draws: 6\n  seed: 9\n  parameters:\n    motor_time_constant: ";
  const spec::Spec s =
      spec::load_spec_text(short_campaign_spec(head + "{distribution: uniform, min: 0, max: 0.2}\n"), "u.yaml");
  const std::vector<DrawResult> all = fly(s, 6);
  for (const DrawResult& r : all) {
    EXPECT_GE(r.parameters.motor_time_constant, 0.0);
    EXPECT_LT(r.parameters.motor_time_constant, 0.2);
  }
  const auto by_lag = [](const DrawResult& x, const DrawResult& y) {
    return x.parameters.motor_time_constant < y.parameters.motor_time_constant;
  };
  const DrawResult& least = *std::min_element(all.begin(), all.end(), by_lag);
  const DrawResult& most = *std::max_element(all.begin(), all.end(), by_lag);
  EXPECT_LT(least.parameters.motor_time_constant, most.parameters.motor_time_constant);
  EXPECT_GT(most.worst_rms(), least.worst_rms());
  // The draw flies the lag draws.csv reports: with that value fixed (printed to round-trip)
  // and the same seed, the same draw gives the same row.
  char value[40];
  std::snprintf(value, sizeof value, "%.17g", most.parameters.motor_time_constant);
  const spec::Spec fixed = spec::load_spec_text(
      short_campaign_spec(head + "{distribution: fixed, value: " + value + "}\n"), "f.yaml");
  CampaignSetup setup;
  setup.spec = &fixed;
  setup.seed = 9;
  EXPECT_EQ(draws_csv({run_draw(setup, most.index)}, fixed.verification), draws_csv({most}, s.verification));
}

TEST(CampaignMotorLag, AFixedLagFliesAsAVehicleWithThatLagUnderSimulate) {
  // GIVEN a campaign that fixes the lag at 30 ms and a spec whose vehicle has T_m = 30 ms
  const spec::Spec campaign = spec::load_spec_text(
      short_campaign_spec(nominal_campaign("{distribution: fixed, value: 0.03}")), "campaign.yaml");
  const spec::Spec vehicle =
      spec::load_spec_text(with_vehicle_lag(short_campaign_spec(nominal_campaign("")), "0.03"), "vehicle.yaml");
  ASSERT_TRUE(vehicle.motor_lag);
  ASSERT_FALSE(campaign.motor_lag);  // the campaign's nominal plant has no lag of its own
  // WHEN the campaign flies its draws and `simulate` flies the vehicle's spec
  const std::vector<DrawResult> draws = fly(campaign, 2);
  // THEN the metrics are the same bits: with every other parameter nominal (a ratio of 1.0
  // multiplies exactly, an offset of 0.0 adds exactly) and no sensor noise, both runs are the
  // same arithmetic on the same plant and controller.
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string name = campaign.verification.scenarios[i];
    const ScenarioOutcome sim = simulated(vehicle, name);
    EXPECT_GT(sim.rms_position_error, 0.0);
    for (const DrawResult& r : draws) expect_same_outcome(r.scenarios[i], sim, name);
  }
  // The vehicle's own spec, flown as a campaign that draws no lag, keeps its 30 ms as well.
  for (const DrawResult& r : fly(vehicle, 1)) {
    EXPECT_EQ(r.parameters.motor_time_constant, 0.03);
    expect_same_outcome(r.scenarios[0], simulated(vehicle, "paper-I"), "own lag");
  }
}

TEST(CampaignMotorLag, ALagOfZeroMeansRotorsWithoutLag) {
  // GIVEN a vehicle with its own 30 ms lag and a campaign that fixes the lag at 0
  const spec::Spec campaign = spec::load_spec_text(
      with_vehicle_lag(short_campaign_spec(nominal_campaign("{distribution: fixed, value: 0}")), "0.03"), "c.yaml");
  ASSERT_TRUE(campaign.motor_lag);
  // THEN each draw flies as the vehicle with plant.motor_lag: off
  const spec::Spec off = spec::load_spec_text(
      replace_once(with_vehicle_lag(short_campaign_spec(nominal_campaign("")), "0.03"), "  actuators: clipped",
                   "  actuators: clipped\n  motor_lag: off"),
      "off.yaml");
  ASSERT_FALSE(off.motor_lag);
  const std::vector<DrawResult> draws = fly(campaign, 1);
  expect_same_outcome(draws[0].scenarios[0], simulated(off, "paper-I"), "paper-I");
  expect_same_outcome(draws[0].scenarios[1], simulated(off, "paper-II"), "paper-II");
}

TEST(CampaignMotorLag, TheReportListsALagTheCampaignFliesAndNoneWhenItFliesNone) {
  // The report.md section of `design --verify-draws`: its table lists what a campaign varies
  // and what it fixes away from the nominal, and a lag of 0 is the nominal.
  auto section = [](const std::string& text) {
    const spec::Spec s = spec::load_spec_text(text, "r.yaml");
    cli::CampaignRun run;
    run.results = fly(s, 2);
    run.summary = summary_json(run.results, s.verification, s.verification.seed, s.file);
    return cli::campaign_report_markdown(run, s.verification, {}, "campaign_");
  };
  const std::string base = short_campaign_spec("  draws: 2\n");
  EXPECT_NE(section(base).find("| motor_time_constant | uniform [0, 0.02] |"), std::string::npos) << section(base);
  EXPECT_NE(section(with_vehicle_lag(base, "0.03")).find("| motor_time_constant | fixed 0.03 |"), std::string::npos);
  const std::string ideal = section(replace_once(base, "  actuators: clipped", "  actuators: ideal"));
  EXPECT_EQ(ideal.find("motor_time_constant"), std::string::npos) << ideal;
  EXPECT_NE(ideal.find("| mass | uniform [0.9, 1.1] |"), std::string::npos) << ideal;
}

// The 1-based line of the first `needle` in `text`.
int line_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

InputError refusal(const std::string& text) {
  try {
    (void)spec::load_spec_text(text, "bad.yaml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return InputError("", 0, "", "");
}

TEST(CampaignMotorLag, ADrawnLagWithIdealActuatorsIsRefusedNamingFileLineFieldAndTheFix) {
  const std::string text = replace_once(
      short_campaign_spec("  parameters:\n    motor_time_constant: {distribution: uniform, min: 0, max: 0.02}\n"),
      "  actuators: clipped", "  actuators: ideal");
  const InputError e = refusal(text);
  const std::string what = e.what();
  EXPECT_EQ(e.field(), "verification.parameters.motor_time_constant");
  EXPECT_EQ(e.file(), "bad.yaml");
  EXPECT_EQ(e.line(), line_of(text, "motor_time_constant:"));
  EXPECT_NE(what.find("plant.actuators: clipped"), std::string::npos) << what;
  EXPECT_NE(what.find("fix it at 0"), std::string::npos) << what;
  // A lag fixed at 0 asks nothing of the rotors and is accepted.
  EXPECT_NO_THROW((void)spec::load_spec_text(
      replace_once(short_campaign_spec("  parameters:\n    motor_time_constant: {distribution: fixed, value: 0}\n"),
                   "  actuators: clipped", "  actuators: ideal"),
      "ok.yaml"));
}

TEST(CampaignMotorLag, ALagThatCanBeNegativeIsRefused) {
  const InputError below = refusal(
      short_campaign_spec("  parameters:\n    motor_time_constant: {distribution: uniform, min: -0.01, max: 0.02}\n"));
  EXPECT_EQ(below.field(), "verification.parameters.motor_time_constant.min");
  EXPECT_NE(std::string(below.what()).find("at least 0 s"), std::string::npos) << below.what();
  const InputError normal = refusal(
      short_campaign_spec("  parameters:\n    motor_time_constant: {distribution: normal, mean: 0.02, stddev: 0.005}\n"));
  EXPECT_EQ(normal.field(), "verification.parameters.motor_time_constant.distribution");
  EXPECT_NE(std::string(normal.what()).find("truncated_normal"), std::string::npos) << normal.what();
  const InputError fixed = refusal(
      short_campaign_spec("  parameters:\n    motor_time_constant: {distribution: fixed, value: -0.01}\n"));
  EXPECT_EQ(fixed.field(), "verification.parameters.motor_time_constant.value");
}

}  // namespace
}  // namespace rotorforge::verify
