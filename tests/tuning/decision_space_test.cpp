// The decision vector: which entries are searched, in log space, within which bounds, and
// which settings are rejected with the key named.
#include <gtest/gtest.h>

#include <cmath>

#include "design/common/errors.hpp"
#include "design/spec/key_table.hpp"
#include "design/tuning/decision_space.hpp"
#include "tests/tuning/short_spec.hpp"

namespace rotorforge::tuning {
namespace {

spec::TuningSettings settings_with(std::vector<std::string> params) {
  spec::TuningSettings t = testing::short_spec().tuning;
  t.parameters = std::move(params);
  return t;
}

std::string field_of(const spec::TuningSettings& t) {
  try {
    DecisionSpace d(t, "x.yaml");
  } catch (const InputError& e) {
    return e.field();
  }
  return "";
}

TEST(DecisionSpace, VectorGainsContributeEveryEntryInOrder) {
  const DecisionSpace d(settings_with({"rho", "boundary_layer", "c", "command_filter.frequency"}), "x.yaml");
  ASSERT_EQ(d.size(), 6u + 1u + 3u + 1u);
  EXPECT_EQ(d.entries()[0].label, "rho[0]");
  EXPECT_EQ(d.entries()[5].label, "rho[5]");
  EXPECT_EQ(d.entries()[6].label, "boundary_layer");
  EXPECT_EQ(d.entries()[9].label, "c[2]");
  EXPECT_EQ(d.entries()[10].label, "command_filter.frequency");
}

TEST(DecisionSpace, DefaultBoundsAreTheKeyTablesAndTheSearchIsInLogSpace) {
  const DecisionSpace d(settings_with({"c"}), "x.yaml");
  const spec::KeyInfo* k = spec::find_key("controller.c");
  ASSERT_NE(k, nullptr);
  EXPECT_EQ(d.entries()[0].min, k->tune_min);
  EXPECT_EQ(d.entries()[0].max, k->tune_max);
  EXPECT_DOUBLE_EQ(d.lower()[1], std::log(k->tune_min));
  EXPECT_DOUBLE_EQ(d.upper()[2], std::log(k->tune_max));
}

TEST(DecisionSpace, SpecBoundsOverrideTheTable) {
  const spec::Spec s = testing::short_spec("  parameters: [k]\n  bounds: {k: [0.1, 3.0]}\n");
  const DecisionSpace d(s.tuning, s.file);
  EXPECT_EQ(d.entries()[1].min, 0.1);
  EXPECT_EQ(d.entries()[1].max, 3.0);
}

TEST(DecisionSpace, EveryTunableGainCanBeBoundedInTheSpec) {
  // The feed-forward filter's frequency is tunable: its bounds key is accepted and applied.
  const spec::Spec s = testing::short_spec(
      "  parameters: [command_filter.feedforward_frequency]\n  bounds: {command_filter.feedforward_frequency: [20, 80]}\n");
  const DecisionSpace d(s.tuning, s.file);
  ASSERT_EQ(d.entries().size(), 1u);
  EXPECT_EQ(d.entries()[0].min, 20.0);
  EXPECT_EQ(d.entries()[0].max, 80.0);
}

TEST(DecisionSpace, DecodeReplacesOnlyTheSearchedGainsAndStaysInBounds) {
  const DecisionSpace d(settings_with({"k", "command_filter.frequency"}), "x.yaml");
  const ControllerGains<double> base = testing::short_spec().controller.gains;
  std::vector<double> x = d.upper();
  x[0] = std::log(0.7);
  const ControllerGains<double> g = d.decode(x, base);
  EXPECT_NEAR(g.k[0], 0.7, 1e-15);
  EXPECT_LE(g.k[1], d.entries()[1].max);
  EXPECT_LE(g.filter_frequency, d.entries()[3].max);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(g.rho[i], base.rho[i]);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(g.c[i], base.c[i]);
  EXPECT_EQ(g.boundary_layer, base.boundary_layer);
  EXPECT_EQ(g.filter_damping, base.filter_damping);
}

TEST(DecisionSpace, EncodeClampsGainsOutsideTheBounds) {
  const DecisionSpace d(settings_with({"boundary_layer"}), "x.yaml");
  ControllerGains<double> g = testing::short_spec().controller.gains;
  g.boundary_layer = 1e3;
  EXPECT_DOUBLE_EQ(d.encode(g)[0], d.upper()[0]);
  g.boundary_layer = 0.1;
  EXPECT_NEAR(std::exp(d.encode(g)[0]), 0.1, 1e-15);
}

TEST(DecisionSpace, RejectsSettingsItCannotSearchNamingTheKey) {
  EXPECT_EQ(field_of(settings_with({})), "tuning.parameters");
  EXPECT_EQ(field_of(settings_with({"c", "rho", "c"})), "tuning.parameters");
  EXPECT_EQ(field_of(settings_with({"max_tilt"})), "tuning.parameters");  // in the table, not tunable
  EXPECT_EQ(field_of(settings_with({"command_filter.damping"})), "tuning.parameters");
  spec::TuningSettings t = settings_with({"c"});
  for (auto& b : t.bounds)
    if (b.first == "c") b.second = {5.0, 1.0};
  EXPECT_EQ(field_of(t), "tuning.bounds.c");
  for (auto& b : t.bounds)
    if (b.first == "c") b.second = {0.0, 1.0};
  EXPECT_EQ(field_of(t), "tuning.bounds.c");
}

}  // namespace
}  // namespace rotorforge::tuning
