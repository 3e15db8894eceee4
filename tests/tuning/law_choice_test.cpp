// Both attitude laws tuned on one cost (law_choice.hpp): the other law's gain list swaps only
// the law's own gains, both tunings run from the same start and budget, and the shipped one
// is the lower cost whichever list the spec gave.
#include <gtest/gtest.h>

#include "design/tuning/law_choice.hpp"
#include "tests/tuning/short_spec.hpp"

namespace rotorforge::tuning {
namespace {

using Names = std::vector<std::string>;

TEST(LawChoice, TheOtherLawsListSwapsOnlyTheLawsOwnGains) {
  EXPECT_EQ(other_law_parameters({"c", "eta", "rho", "k", "command_filter.frequency"}),
            (Names{"c", "k_bs", "rho", "command_filter.frequency"}));
  EXPECT_EQ(other_law_parameters({"c", "boundary_layer", "integral"}), (Names{"c", "k_bs", "integral"}));
  EXPECT_EQ(other_law_parameters({"rho", "k_bs"}), (Names{"rho", "k", "eta"}));
  // A list of shared gains only has no other law to tune.
  EXPECT_EQ(other_law_parameters({"c", "rho"}), (Names{"c", "rho"}));
}

TEST(LawChoice, BothLawsAreTunedAndTheLowerCostShips) {
  const spec::Spec s = testing::short_spec("  budget: 8\n  ipopt: false\n  parameters: [c, k, rho]\n");
  const LawChoice c = tune_laws(s);
  ASSERT_EQ(c.results.size(), 2u);
  EXPECT_EQ(c.results[0].controller, runs::ControllerKind::kBsmc);
  EXPECT_EQ(c.results[1].controller, runs::ControllerKind::kBackstepping);
  EXPECT_EQ(c.results[0].evaluations, c.results[1].evaluations);
  const std::size_t lower = c.results[1].final.cost < c.results[0].final.cost ? 1 : 0;
  EXPECT_EQ(c.chosen, lower);
  EXPECT_EQ(&c.shipped(), &c.results[lower]);
  EXPECT_EQ(c.result_for(runs::ControllerKind::kBackstepping), &c.results[1]);
  EXPECT_NE(c.reason.find(runs::to_string(c.shipped().controller)), std::string::npos) << c.reason;
}

TEST(LawChoice, WithCompareLawsOffOnlyTheSpecsLawIsTuned) {
  const spec::Spec s =
      testing::short_spec("  budget: 4\n  ipopt: false\n  compare_laws: false\n  parameters: [c, k_bs]\n");
  const LawChoice c = tune_laws(s);
  ASSERT_EQ(c.results.size(), 1u);
  EXPECT_EQ(c.shipped().controller, runs::ControllerKind::kBackstepping);
  EXPECT_EQ(c.result_for(runs::ControllerKind::kBsmc), nullptr);
}

}  // namespace
}  // namespace rotorforge::tuning
