// The scenario set: the named scenarios as the spec defines them, then seeded Monte Carlo
// draws of the plant around scenario III within the stated ranges.
#include <gtest/gtest.h>

#include <set>

#include "design/common/errors.hpp"
#include "design/tuning/scenario_set.hpp"
#include "tests/tuning/short_spec.hpp"

namespace rotorforge::tuning {
namespace {

TEST(ScenarioSet, NamedScenariosFirstThenTheDrawsBasedOnScenarioIII) {
  const spec::Spec s = testing::short_spec("  monte_carlo: 3\n");
  const std::vector<sim::Scenario> set = tuning_scenarios(s);
  ASSERT_EQ(set.size(), 5u);
  EXPECT_EQ(set[0].name, "short-I");
  EXPECT_EQ(set[1].name, "short-II");
  EXPECT_EQ(set[1].inertia_scale[0], 0.75);  // paper-II's perturbation kept
  EXPECT_EQ(set[2].name, "mc-1");
  EXPECT_EQ(set[4].name, "mc-3");
  const sim::Scenario& base = *sim::find_scenario(s.scenarios, "paper-III");
  for (std::size_t i = 2; i < set.size(); ++i) {
    EXPECT_EQ(set[i].duration, base.duration) << "the spec's shortened paper-III is the base";
    EXPECT_TRUE(set[i].noise.enabled);
  }
}

TEST(ScenarioSet, DrawsStayInTheirRangesAndHaveFreshNoiseSeeds) {
  sim::Scenario base = *sim::find_scenario(sim::builtin_scenarios(), "paper-III");
  const std::vector<sim::Scenario> d = monte_carlo_draws(base, 200, 42);
  std::set<std::uint64_t> seeds;
  double lo = 10, hi = 0;
  for (const sim::Scenario& s : d) {
    for (double j : s.inertia_scale) {
      EXPECT_GE(j, 0.75);
      EXPECT_LT(j, 1.45);
      lo = std::min(lo, j);
      hi = std::max(hi, j);
    }
    EXPECT_GE(s.mass_scale, 0.9);
    EXPECT_LT(s.mass_scale, 1.1);
    seeds.insert(s.noise.seed);
  }
  EXPECT_EQ(seeds.size(), d.size());
  // 600 uniform draws cover the range: not stuck at one value.
  EXPECT_LT(lo, 0.8);
  EXPECT_GT(hi, 1.4);
}

TEST(ScenarioSet, TheSameSeedGivesTheSameDrawsAndAnotherSeedOthers) {
  sim::Scenario base = *sim::find_scenario(sim::builtin_scenarios(), "paper-III");
  const auto a = monte_carlo_draws(base, 4, 7), b = monte_carlo_draws(base, 4, 7), c = monte_carlo_draws(base, 4, 8);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(a[i].inertia_scale, b[i].inertia_scale);
    EXPECT_EQ(a[i].mass_scale, b[i].mass_scale);
    EXPECT_EQ(a[i].noise.seed, b[i].noise.seed);
    EXPECT_NE(a[i].noise.seed, c[i].noise.seed);
    EXPECT_NE(a[i].inertia_scale, c[i].inertia_scale);
  }
}

TEST(ScenarioSet, AnEmptySetIsAnInputError) {
  spec::Spec s = testing::short_spec("  monte_carlo: 0\n");
  s.tuning.scenarios.clear();
  try {
    tuning_scenarios(s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "tuning.scenarios");
  }
}

}  // namespace
}  // namespace rotorforge::tuning
