// Every vehicle preset through `rotorforge design`, as a new user would start: the preset's
// vehicle, clipped rotors and its motor lag (the defaults), a tiny tuning budget. The
// design must be flyable (exit 0: no tuning run diverges or asks the rotors for the
// impossible), and the report must say the motor lag was flown.
#include <gtest/gtest.h>

#include <string>

#include "design/spec/vehicle_presets.hpp"
#include "tests/cli/cli_runner.hpp"

namespace rotorforge {
namespace {

namespace fs = std::filesystem;
using testing::run_cli;
using testing::TempDir;

class PresetDesign : public ::testing::TestWithParam<std::string> {};

TEST_P(PresetDesign, IsFlyableWithClippedRotorsAndMotorLag) {
  TempDir dir;
  // The controller settings a user sets first: a tilt limit and a ramp-in onto the
  // reference from the start offset (the vehicle is the preset's alone).
  const fs::path spec = dir.write("preset.yaml", "vehicle: {preset: " + GetParam() + R"(}
controller: {max_tilt: 0.5, reference_ramp: 5.0}
tuning:
  scenarios: [paper-I-offset]
  budget: 6
  monte_carlo: 0
  ipopt: false
  threads: 2
)");
  const testing::CliResult r = run_cli("-q design " + spec.string() + " -o " + dir.str() + "/out");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string md = testing::read_file(dir.path() / "out" / "report.md");
  EXPECT_NE(md.find("**clipped**"), std::string::npos) << md;
  if (GetParam() != "paper") {
    EXPECT_NE(md.find("motor lag: **on**"), std::string::npos) << md;
  }
  EXPECT_NE(md.find("Vehicle preset `" + GetParam() + "`"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Presets, PresetDesign,
                         ::testing::Values("paper", "crazyflie-2.1", "asctec-hummingbird", "generic-450"),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           std::string n = i.param;
                           for (char& c : n)
                             if (c == '-' || c == '.') c = '_';
                           return n;
                         });

TEST(PresetDesign, EveryPresetIsTested) { EXPECT_EQ(spec::vehicle_presets().size(), 4u); }

}  // namespace
}  // namespace rotorforge
