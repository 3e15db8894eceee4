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

TEST(SimulateDesign, NoisyVariantsCorruptOnlyTheObserversMeasurements) {
  TempDir d;
  const std::string sim = "-q simulate --scenario ";
  // GIVEN the built-in spec: the plain sine fault is noise-free, its -noisy variant reads y
  // with observer.measurement_noise
  ASSERT_EQ(run_cli(sim + "takeoff-sine-fault -o " + d.str() + "/plain").code, 0);
  const CliResult noisy = run_cli(sim + "takeoff-sine-fault-noisy -o " + d.str() + "/noisy");
  ASSERT_EQ(noisy.code, 0) << noisy.err;
  EXPECT_NE(fault_rms(d.path() / "plain"), fault_rms(d.path() / "noisy"));
  // WHEN the spec sets the noise to zero, THEN the noisy variant is the plain flight exactly
  const CliResult spec = run_cli("spec --print");
  ASSERT_EQ(spec.code, 0);
  std::string text = spec.out;
  const std::size_t at = text.find("\nobserver:");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 10, "\n  measurement_noise: [0, 0]");
  const fs::path quiet = d.write("quiet.yaml", text);
  ASSERT_EQ(run_cli(sim + "takeoff-sine-fault-noisy " + quiet.string() + " -o " + d.str() + "/zero").code, 0);
  EXPECT_EQ(fault_rms(d.path() / "plain"), fault_rms(d.path() / "zero"));
  // AND a bad noise entry is a bad input naming the file, line and field
  text.replace(text.find("[0, 0]"), 6, "[0, -1]");
  const CliResult bad = run_cli(sim + "takeoff-sine-fault-noisy " + d.write("bad.yaml", text).string() + " -o " +
                                d.str() + "/bad");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("bad.yaml:"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("observer.measurement_noise"), std::string::npos) << bad.err;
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
