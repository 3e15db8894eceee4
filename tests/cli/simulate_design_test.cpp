// `simulate --design DESIGN.json` flies a design as shipped: its gains and its observer's
// very matrices, not the spec's observer block designed again.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace rotorforge::testing {
namespace {

namespace fs = std::filesystem;

double fault_rms(const fs::path& dir) {
  return nlohmann::json::parse(read_file(dir / "metrics.json"))["fault_rms_error"].get<double>();
}

TEST(SimulateDesign, FliesTheDesignsObserverAsShipped) {
  TempDir d;
  // GIVEN the built-in spec's design.json
  ASSERT_EQ(run_cli("-q generate -o " + d.str() + "/gen").code, 0);
  const fs::path design = d.path() / "gen/design.json";
  // WHEN it is flown on the sine fault, THEN it matches the spec's own observer
  const std::string sine = "-q simulate --scenario takeoff-sine-fault -o ";
  ASSERT_EQ(run_cli(sine + d.str() + "/spec").code, 0);
  const CliResult shipped = run_cli(sine + d.str() + "/shipped --design " + design.string());
  ASSERT_EQ(shipped.code, 0) << shipped.err;
  EXPECT_EQ(fault_rms(d.path() / "spec"), fault_rms(d.path() / "shipped"));
  // GIVEN the same design with a ten times higher learning rate (Gamma and Gamma F)
  nlohmann::json j = nlohmann::json::parse(read_file(design));
  j["observer"]["Gamma"][0][0] = 10.0 * j["observer"]["Gamma"][0][0].get<double>();
  for (auto& g : j["observer"]["GammaF"][0]) g = 10.0 * g.get<double>();
  const fs::path faster = d.write("faster.json", j.dump(2));
  // THEN the flight uses it: law (49) tracks the sine far better than with Gamma = 10
  ASSERT_EQ(run_cli(sine + d.str() + "/faster --design " + faster.string()).code, 0);
  EXPECT_LT(fault_rms(d.path() / "faster"), 0.5 * fault_rms(d.path() / "shipped"));
}

TEST(SimulateDesign, DesignExcludesGainsAndObserverLawAndABadFileIsExit2) {
  TempDir d;
  ASSERT_EQ(run_cli("-q generate -o " + d.str() + "/gen").code, 0);
  const std::string design = d.str() + "/gen/design.json";
  const CliResult both = run_cli("simulate --design " + design + " --gains " + design + " -o " + d.str() + "/a");
  EXPECT_EQ(both.code, 2);
  EXPECT_NE(both.err.find("--design"), std::string::npos) << both.err;
  EXPECT_EQ(run_cli("simulate --design " + design + " --observer-law fast -o " + d.str() + "/b").code, 2);
  const fs::path bad = d.write("bad.json", "{\"format\": \"nope\"}");
  const CliResult r = run_cli("simulate --design " + bad.string() + " -o " + d.str() + "/c");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d.path() / "c"));
}

}  // namespace
}  // namespace rotorforge::testing
