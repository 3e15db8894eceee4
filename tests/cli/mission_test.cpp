// A user's own mission, end to end: a spec whose scenario is a waypoint CSV next to it is
// designed (tuned for that mission, small budget), verified, flown again with the tuned
// gains, and generated into a header.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_runner.hpp"

namespace rotorforge {
namespace {

namespace fs = std::filesystem;
using testing::run_cli;
using testing::TempDir;

TEST(Mission, AWaypointCsvSpecDesignsVerifiesAndGenerates) {
  TempDir dir;
  fs::create_directories(dir.path() / "mission");
  dir.write("mission/wp.csv", "t,x,y,z,yaw\n0,0,0,0,0\n2,0,0,1,0\n4,1,0,1,0.2\n6,1,1,1,0\n");
  const fs::path spec = dir.write("mission/spec.yaml", R"(vehicle: {preset: paper, max_rotor_speed: 0}
simulation:
  window: [1.0, 6.0]
scenarios:
  - name: my-waypoints
    description: A user's own mission from wp.csv
    duration: 6
    reference: {type: waypoints, file: wp.csv}
tuning:
  scenarios: [my-waypoints]
  monte_carlo: 0
  budget: 6
  threads: 2
  ipopt: false
codegen:
  namespace: my_quad
)");
  // GIVEN the spec, run from another folder (the CSV is found beside the spec)
  // WHEN designing
  const testing::CliResult d = testing::run_cli_in(dir.path(), "-q design mission/spec.yaml -o out");
  ASSERT_EQ(d.code, 0) << d.err;
  // THEN the tuning and the verification flew the mission
  const std::string md = testing::read_file(dir.path() / "out" / "report.md");
  EXPECT_NE(md.find("| my-waypoints | bsmc | design |"), std::string::npos) << md;
  EXPECT_NE(md.find("| my-waypoints | bsmc | rigid_body |"), std::string::npos);
  const auto rows = md.find("| my-waypoints | bsmc | design |");
  ASSERT_NE(rows, std::string::npos);
  EXPECT_EQ(md.substr(rows, md.find('\n', rows) - rows).find("| yes |"), std::string::npos) << "diverged";
  ASSERT_TRUE(fs::exists(dir.path() / "out" / "my_quad.hpp"));
  // AND the tuned gains fly the mission again within a few centimetres
  const testing::CliResult s = testing::run_cli_in(
      dir.path(), "-q simulate mission/spec.yaml --scenario my-waypoints --gains out/gains.json -o sim");
  ASSERT_EQ(s.code, 0) << s.err;
  const nlohmann::json m = nlohmann::json::parse(testing::read_file(dir.path() / "sim" / "metrics.json"));
  EXPECT_FALSE(m["diverged"].get<bool>());
  EXPECT_LT(m["rms_position_error"].get<double>(), 0.05);
  // The trace's reference passes through the waypoint at t = 4 s.
  const std::string trace = testing::read_file(dir.path() / "sim" / "trace.csv");
  EXPECT_NE(trace.find("\n4,"), std::string::npos);
  // AND the design generates the same header again
  const testing::CliResult g = run_cli("-q generate " + (dir.path() / "out" / "design.json").string() + " -o " + dir.str() + "/gen");
  ASSERT_EQ(g.code, 0) << g.err;
  EXPECT_EQ(testing::read_file(dir.path() / "gen" / "my_quad.hpp"), testing::read_file(dir.path() / "out" / "my_quad.hpp"));
}

TEST(Mission, ABadWaypointCsvIsAnInputErrorNamingTheCsvLineAndColumn) {
  TempDir dir;
  dir.write("wp.csv", "t,x,y,z,yaw\n0,0,0,0,0\n2,0,0,one,0\n");
  const fs::path spec = dir.write("spec.yaml", "vehicle: {preset: paper, max_rotor_speed: 0}\nscenarios:\n  - name: m\n    reference: {type: waypoints, file: wp.csv}\n");
  const testing::CliResult r = run_cli("-q design " + spec.string() + " -o " + dir.str() + "/out --no-tune");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find((dir.path() / "wp.csv").string() + ":3: z: expected a number, got `one`"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

}  // namespace
}  // namespace rotorforge
