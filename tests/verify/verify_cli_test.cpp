// `rotorforge verify` as a user runs it: the files of a campaign, outputs that do not depend
// on --threads, a draw replayed alone, a design.json flown as shipped, and bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "verify_test_spec.hpp"

namespace rotorforge::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  return out;
}

TEST(VerifyCommand, WritesDrawsSummaryAndPlots) {
  TempDir d;
  const fs::path spec = d.write("c.yaml", short_campaign_spec(kMixedCampaign));
  const CliResult r = run_cli("verify " + spec.string() + " -o " + d.str() + "/out --threads 2");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<std::string> rows = lines(read_file(d.path() / "out/draws.csv"));
  ASSERT_EQ(rows.size(), 7u);  // header + 6 draws
  const std::vector<std::string> header = cells(rows[0]);
  EXPECT_EQ(header[0], "draw");
  EXPECT_EQ(header[3], "mass_scale");
  EXPECT_NE(std::find(header.begin(), header.end(), "paper-II:rms_position_error"), header.end());
  EXPECT_EQ(cells(rows[6])[0], "5");
  const auto s = nlohmann::json::parse(read_file(d.path() / "out/summary.json"));
  EXPECT_EQ(s["draws"], 6);
  EXPECT_EQ(s["seed"], 7);
  const double rate = s["pass_rate"].get<double>();
  EXPECT_LE(s["pass_rate_wilson_95"][0].get<double>(), rate);
  EXPECT_GE(s["pass_rate_wilson_95"][1].get<double>(), rate);
  EXPECT_EQ(s["passed"].get<long>() + s["failed"].get<long>(), 6);
  EXPECT_EQ(s["worst_draws"]["rms_position_error"].size(), 5u);
  EXPECT_LE(s["percentiles"]["rms_position_error"]["p50"].get<double>(),
            s["percentiles"]["rms_position_error"]["max"].get<double>());
  if (!r.err.empty() && r.err.find("gnuplot not found") != std::string::npos) GTEST_SKIP() << "no gnuplot";
  EXPECT_TRUE(fs::exists(d.path() / "out/rms_histogram.png"));
  EXPECT_TRUE(fs::exists(d.path() / "out/scatter_mass_scale.png"));
  EXPECT_TRUE(fs::exists(d.path() / "out/scatter_wind_x.png"));
  EXPECT_FALSE(fs::exists(d.path() / "out/scatter_gust_intensity.png"));  // fixed: not varied
}

TEST(VerifyCommand, OutputsAreTheSameBytesForAnyThreadCountAndSeedChangesThem) {
  TempDir d;
  const fs::path spec = d.write("c.yaml", short_campaign_spec(kMixedCampaign));
  ASSERT_EQ(run_cli("verify -q " + spec.string() + " -o " + d.str() + "/t1 --threads 1").code, 0);
  ASSERT_EQ(run_cli("verify -q " + spec.string() + " -o " + d.str() + "/t2 --threads 2").code, 0);
  ASSERT_EQ(run_cli("verify -q " + spec.string() + " -o " + d.str() + "/s8 --seed 8").code, 0);
  for (const char* f : {"draws.csv", "summary.json"}) {
    EXPECT_EQ(read_file(d.path() / "t1" / f), read_file(d.path() / "t2" / f)) << f;
    EXPECT_NE(read_file(d.path() / "t1" / f), read_file(d.path() / "s8" / f)) << f;
  }
}

TEST(VerifyCommand, ADrawReplaysAloneWithItsTraces) {
  TempDir d;
  const fs::path spec = d.write("c.yaml", short_campaign_spec(kMixedCampaign));
  ASSERT_EQ(run_cli("verify -q " + spec.string() + " -o " + d.str() + "/all").code, 0);
  const CliResult r = run_cli("verify " + spec.string() + " --draw 4 -o " + d.str() + "/k");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(read_file(d.path() / "k/draw.json"));
  EXPECT_EQ(j["draw"], 4);
  const std::vector<std::string> rows = lines(read_file(d.path() / "all/draws.csv"));
  const std::vector<std::string> header = cells(rows[0]), row = cells(rows[5]);
  ASSERT_EQ(row[0], "4");
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c] == "mass_scale") {
      EXPECT_EQ(std::stod(row[c]), j["parameters"]["mass_scale"].get<double>());
    }
    if (header[c] == "paper-II:rms_position_error") {
      EXPECT_EQ(std::stod(row[c]), j["scenarios"]["paper-II"]["rms_position_error"].get<double>());
    }
  }
  EXPECT_TRUE(fs::exists(d.path() / "k/paper-I_trace.csv"));
  EXPECT_TRUE(fs::exists(d.path() / "k/paper-II_metrics.json"));
}

TEST(VerifyCommand, ADesignJsonFliesAsTheSpecItCameFrom) {
  TempDir d;
  const fs::path spec = d.write("c.yaml", short_campaign_spec(kMixedCampaign));
  ASSERT_EQ(run_cli("-q generate " + spec.string() + " -o " + d.str() + "/gen").code, 0);
  ASSERT_EQ(run_cli("verify -q " + spec.string() + " -o " + d.str() + "/from_spec --draws 3").code, 0);
  const CliResult r =
      run_cli("verify -q " + d.str() + "/gen/design.json --spec " + spec.string() + " -o " + d.str() + "/from_design --draws 3");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_file(d.path() / "from_design/draws.csv"), read_file(d.path() / "from_spec/draws.csv"));
}

TEST(VerifyCommand, AFixedMotorLagFliesAsSimulateFliesAVehicleWithThatLag) {
  // GIVEN a campaign fixing the rotors' lag at 30 ms, every other parameter nominal, and the
  // same vehicle with motor_time_constant: 0.03 in its spec
  TempDir d;
  const fs::path campaign = d.write(
      "c.yaml", short_campaign_spec(nominal_campaign("{distribution: fixed, value: 0.03}", "[paper-I]")));
  const fs::path vehicle = d.write("v.yaml", with_vehicle_lag(short_campaign_spec(nominal_campaign("")), "0.03"));
  const fs::path plain = d.write("p.yaml", short_campaign_spec(nominal_campaign("")));
  ASSERT_EQ(run_cli("verify -q " + campaign.string() + " -o " + d.str() + "/verify").code, 0);
  for (const char* s : {"v", "p"}) {
    const CliResult r = run_cli("-q simulate " + d.str() + "/" + s + ".yaml --scenario paper-I --controller bsmc -o " +
                                d.str() + "/sim_" + s);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  // WHEN draws.csv and simulate's metrics.json are read back (both print round-trip digits)
  const std::vector<std::string> rows = lines(read_file(d.path() / "verify/draws.csv"));
  ASSERT_EQ(rows.size(), 3u);
  const std::vector<std::string> header = cells(rows[0]);
  const auto lagged = nlohmann::json::parse(read_file(d.path() / "sim_v/metrics.json"));
  const auto unlagged = nlohmann::json::parse(read_file(d.path() / "sim_p/metrics.json"));
  // THEN every draw has simulate's errors to the last bit, which the same vehicle without lag
  // does not have
  int compared = 0;
  for (std::size_t row = 1; row < rows.size(); ++row) {
    const std::vector<std::string> c = cells(rows[row]);
    for (std::size_t k = 0; k < header.size(); ++k) {
      if (header[k] == "motor_time_constant") {
        EXPECT_EQ(std::stod(c[k]), 0.03);
      }
      for (const char* m : {"rms_position_error", "max_position_error", "final_position_error"}) {
        if (header[k] != std::string("paper-I:") + m) continue;
        EXPECT_EQ(std::stod(c[k]), lagged[m].get<double>()) << m;
        EXPECT_NE(std::stod(c[k]), unlagged[m].get<double>()) << m;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 6);
}

TEST(VerifyCommand, BadInputExitsTwoAndWritesNothing) {
  TempDir d;
  const fs::path spec = d.write("bad.yaml", short_campaign_spec("  parameters:\n    mass: {distribution: uniform, min: 1.2, max: 1.1}\n"));
  CliResult r = run_cli("verify " + spec.string() + " -o " + d.str() + "/out");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.yaml:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("verification.parameters.mass.max"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d.path() / "out"));
  r = run_cli("verify --draws 0 -o " + d.str() + "/out");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--draws"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d.path() / "out"));
}

TEST(VerifyCommand, ABuildWithoutMpiRefusesToRunUnderALauncher) {
#ifdef ROTORFORGE_TEST_HAVE_MPI
  GTEST_SKIP() << "built with MPI: the launcher test runs under mpirun (verify_mpi)";
#else
  TempDir d;
  const CliResult r = run_cli_command("OMPI_COMM_WORLD_SIZE=3 OMPI_COMM_WORLD_RANK=0 " + std::string(ROTORFORGE_EXE) +
                                      " verify --draws 2 -o " + d.str() + "/out");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("built without MPI"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d.path() / "out"));
#endif
}

}  // namespace
}  // namespace rotorforge::testing
