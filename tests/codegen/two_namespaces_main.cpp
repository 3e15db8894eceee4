// Two generated namespaces link into one C++14 program and compile in one translation unit;
// each keeps its own design.
#include <gtest/gtest.h>

#include "alt_ctrl.hpp"
#include "paper_double.hpp"
#include "tests/codegen/two_namespaces.hpp"

namespace rotorforge {
namespace testing {
namespace {

TEST(TwoNamespaces, EachControllerKeepsItsOwnDesign) {
  // GIVEN both headers in this translation unit and each alone in another one
  const FirstCommand paper = paper_first_command(), alt = alt_first_command();
  // THEN the same controller gives the same command wherever it is compiled
  EXPECT_EQ((first_command<paper_double::Controller, paper_double::Reference>()), paper.u);
  EXPECT_EQ((first_command<alt_ctrl::Controller, alt_ctrl::Reference>()), alt.u);
  // AND the two designs differ (other gains, another sample period)
  EXPECT_NE(paper.u, alt.u);
  EXPECT_EQ(paper_double::Controller::kSamplePeriod, 0.001);
  EXPECT_EQ(alt_ctrl::Controller::kSamplePeriod, 0.002);
}

TEST(TwoNamespaces, BakedConstantsAreDefinedOncePerProgram) {
  // kSamplePeriod odr-used in three translation units is one object (C++14 has no inline
  // variables; the header defines its constants as static members of a class template).
  EXPECT_EQ(&paper_double::Controller::kSamplePeriod, paper_first_command().sample_period_address);
  EXPECT_EQ(&alt_ctrl::Controller::kSamplePeriod, alt_first_command().sample_period_address);
  EXPECT_NE(paper_first_command().sample_period_address, alt_first_command().sample_period_address);
}

}  // namespace
}  // namespace testing
}  // namespace rotorforge
