// The CLI contract of ARCHITECTURE.md: files written, exit codes, errors naming file, line
// and field, and no partial output after a failure.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <vector>

#include "cli_runner.hpp"

namespace rotorforge::testing {
namespace {

namespace fs = std::filesystem;

TEST(Cli, SimulateOpenLoopWritesTheContractFiles) {
  TempDir d;
  const fs::path u = d.write("U.csv", "t,U1,U2,U3,U4\n0,0,0,0,9.81\n2,0,0,0,9.91\n");
  const CliResult r = run_cli("simulate --scenario paper-I --controller openloop --inputs " + u.string() + " -o " +
                              d.str() + "/out");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string trace = read_file(d.path() / "out/trace.csv");
  EXPECT_EQ(trace.substr(0, trace.find('\n')),
            "t,phi,dphi,theta,dtheta,psi,dpsi,x,dx,y,dy,z,dz,x_r,y_r,z_r,psi_r,U1,U2,U3,U4,"
            "rotor_speed_squared_requested_1,rotor_speed_squared_requested_2,rotor_speed_squared_requested_3,"
            "rotor_speed_squared_requested_4,rotor_speed_squared_1,rotor_speed_squared_2,rotor_speed_squared_3,"
            "rotor_speed_squared_4");
  const auto m = nlohmann::json::parse(read_file(d.path() / "out/metrics.json"));
  for (const char* key : {"scenario", "controller", "rms_position_error", "max_position_error", "rms_yaw_error",
                          "final_position_error", "diverged", "window", "saturation_fraction"})
    EXPECT_TRUE(m.contains(key)) << key;
  EXPECT_EQ(m["controller"], "openloop");
  EXPECT_EQ(m["window"][1], 20.0);
  // U4 = g + 0.1 from t = 2 s: the vehicle climbs about 0.05 * 18^2 = 16 m, close to z_r(20) = 10 m.
  EXPECT_GT(m["final_position_error"].get<double>(), 1.0);
  EXPECT_FALSE(m["diverged"].get<bool>());
}

TEST(Cli, SpecPrintIsTheBuiltinSpec) {
  const CliResult r = run_cli("spec --print");
  ASSERT_EQ(r.code, 0);
  EXPECT_EQ(r.out, read_file(fs::path(ROTORFORGE_SOURCE_DIR) / "examples/paper.yaml"));
}

struct BadRun {
  const char* name;
  const char* spec;      // written to bad.yaml when not empty
  const char* args;      // {spec} and {dir} are replaced
  int code;
  const char* message;   // expected in stderr
};

void PrintTo(const BadRun& c, std::ostream* os) { *os << c.name; }

class BadInput : public ::testing::TestWithParam<BadRun> {};

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

// A spec whose only content is its vehicle, for the cases about something else.
constexpr const char* kVehicle = "vehicle: {preset: paper}\n";

TEST_P(BadInput, ExitsWithTheContractCodeAndLeavesTheFolderAsItWas) {
  const BadRun& c = GetParam();
  TempDir d;
  d.write("keep.txt", "existing output\n");
  const fs::path spec = d.write("bad.yaml", c.spec);
  const std::string before = d.listing();
  const std::string args = replace_all(replace_all(c.args, "{spec}", spec.string()), "{dir}", d.str());
  const CliResult r = run_cli(args);
  EXPECT_EQ(r.code, c.code) << r.err;
  EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  EXPECT_EQ(d.listing(), before) << "the output folder changed";
}

INSTANTIATE_TEST_SUITE_P(
    Contract, BadInput,
    ::testing::Values(
        BadRun{"ZeroMass", "vehicle:\n  mass: 0\n", "simulate {spec} -o {dir}", 2, "bad.yaml:2: vehicle.mass"},
        BadRun{"TypoKey", "vehicle:\n  inertia: [1, 1, 1]\n  mas: 2\n", "simulate {spec} -o {dir}", 2,
               "did you mean `mass`"},
        BadRun{"UnknownScenario", kVehicle, "simulate {spec} --scenario paper-IV -o {dir}", 2, "unknown scenario `paper-IV`"},
        BadRun{"UnknownController", kVehicle, "simulate {spec} --controller pid -o {dir}", 2, "unknown controller `pid`"},
        BadRun{"OpenLoopWithoutInputs", kVehicle, "simulate {spec} --controller openloop -o {dir}", 2, "--inputs"},
        BadRun{"MissingInputs", kVehicle, "simulate {spec} --controller openloop --inputs {dir}/none.csv -o {dir}", 2,
               "none.csv"},
        BadRun{"UnreadableSpec", "", "simulate {dir}/missing.yaml -o {dir}", 2, "missing.yaml"},
        BadRun{"NoOutput", kVehicle, "simulate {spec}", 2, "--output"},
        BadRun{"OutputIsAFile", kVehicle, "simulate {spec} -o {dir}/keep.txt", 2, "not a folder"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Cli, UnwritableOutputFolderIsExit2) {
  if (::geteuid() == 0) GTEST_SKIP() << "root can write anywhere";
  TempDir d;
  fs::create_directories(d.path() / "ro");
  fs::permissions(d.path() / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  const CliResult r = run_cli("simulate -o " + d.str() + "/ro/out");
  EXPECT_EQ(r.code, 2);
}

TEST(Cli, FailedRunDoesNotCreateTheOutputFolder) {
  TempDir d;
  const CliResult r = run_cli("simulate --scenario nope -o " + d.str() + "/new");
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(fs::exists(d.path() / "new"));
}

}  // namespace
}  // namespace rotorforge::testing

namespace rotorforge::testing {
namespace {

TEST(CliDesign, BuiltinSpecWritesEveryFileAndTheReportHoldsTheMetricsTable) {
  TempDir d;
  const CliResult r = run_cli("design -o " + d.str() + "/out --budget 4 --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"design.json", "paper_bsmc.hpp", "report.md", "observer.json", "gains.json", "history.csv"})
    EXPECT_TRUE(fs::exists(d.path() / "out" / f)) << f;
  const std::string report = read_file(d.path() / "out/report.md");
  EXPECT_NE(report.find("| scenario | controller | plant | RMS position error [m]"), std::string::npos);
  EXPECT_NE(report.find("| paper-III | bsmc | rigid_body |"), std::string::npos);
  EXPECT_NE(report.find("Certificate** (Eigen, independent of the solver): passed"), std::string::npos);
  // Both attitude laws were tuned, and the one that ships is the one design.json names.
  EXPECT_NE(report.find("| bsmc | "), std::string::npos);
  EXPECT_NE(report.find("| backstepping | "), std::string::npos);
  const std::size_t table = report.find("### Attitude law");
  ASSERT_NE(table, std::string::npos);
  const std::size_t yes = report.find("| yes |", table);
  ASSERT_NE(yes, std::string::npos);
  const std::string row = report.substr(report.rfind('\n', yes) + 1, yes - report.rfind('\n', yes));
  const std::string design = read_file(d.path() / "out/design.json");
  const bool bsmc_shipped = row.rfind("| bsmc |", 0) == 0;
  EXPECT_NE(design.find(bsmc_shipped ? "\"sliding_mode\"" : "\"backstepping\""), std::string::npos) << row;
  // Chattering of the shipped switching function against the sign law's, at the same gains.
  EXPECT_NE(report.find("### Chattering against the sign law"), std::string::npos);
  // Staging leftovers never remain.
  for (const auto& e : fs::directory_iterator(d.path() / "out"))
    EXPECT_NE(e.path().filename().string().rfind(".rotorforge-staging", 0), 0u) << e.path();
  // The all-rotor observer ships: design.json's rotor_observer block, the header's
  // FaultTolerantController.
  const nlohmann::json j = nlohmann::json::parse(design);
  ASSERT_TRUE(j.contains("rotor_observer"));
  EXPECT_EQ(j["rotor_observer"]["L"].size(), 8u);
  EXPECT_GT(j["rotor_observer"]["certificate"]["decay_rate"].get<double>(), 0.0);
  EXPECT_NE(read_file(d.path() / "out/paper_bsmc.hpp").find("class FaultTolerantController"), std::string::npos);
  // and `simulate --design` flies the rotor loss with the block as shipped: a block with a
  // hundred times slower learning rate (Gamma F / 100) is what flies when given
  const std::string loss = "-q simulate --scenario helix-rotor1-loss-40-ftc --design ";
  const CliResult shipped = run_cli(loss + d.str() + "/out/design.json -o " + d.str() + "/shipped");
  ASSERT_EQ(shipped.code, 0) << shipped.err;
  nlohmann::json slow = j;
  for (auto& row : slow["rotor_observer"]["GammaF"])
    for (auto& g : row) g = g.get<double>() / 100.0;
  const fs::path slow_file = d.write("slow.json", slow.dump(2));
  ASSERT_EQ(run_cli(loss + slow_file.string() + " -o " + d.str() + "/slow").code, 0);
  auto rms = [&](const char* dir) {
    return nlohmann::json::parse(read_file(d.path() / dir / "metrics.json"))["rms_position_error"].get<double>();
  };
  EXPECT_GT(rms("slow"), rms("shipped"));
  // and a block of the wrong size is a bad input naming the field, nothing written
  nlohmann::json bad = j;
  bad["rotor_observer"]["L"].erase(0);
  const CliResult refused =
      run_cli(loss + d.write("bad.json", bad.dump(2)).string() + " -o " + d.str() + "/bad");
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("rotor_observer.L"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(d.path() / "bad"));
}

TEST(CliDesign, TypoInASpecKeyIsRejectedWithSuggestionAndLineAndNothingIsWritten) {
  TempDir d;
  const fs::path spec = d.write("typo.yaml", "vehicle:\n  mass: 2.0\ncontroller:\n  rho: [2, 2, 2, 2, 2, 2]\n  swiching: sign\n");
  const std::string before = d.listing();
  const CliResult r = run_cli("design " + spec.string() + " -o " + d.str() + " --no-tune");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("typo.yaml:5: controller.swiching"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean `switching`"), std::string::npos) << r.err;
  EXPECT_EQ(d.listing(), before);
}

}  // namespace
}  // namespace rotorforge::testing
