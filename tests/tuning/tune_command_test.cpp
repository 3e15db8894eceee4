// `rotorforge tune` as a user runs it: the files it writes, --json, the exit codes of bad
// input (2) and of a problem without a stable answer (1), and no output left behind on
// failure.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_runner.hpp"
#include "tests/tuning/short_spec.hpp"

namespace rotorforge {
namespace {

using testing::run_cli;
using testing::TempDir;

TEST(TuneCommand, WritesGainsHistoryAndPlotAndPrintsJsonOnRequest) {
  TempDir tmp;
  const auto spec = tmp.write("short.yaml", testing::short_spec_yaml());
  const std::string out = (tmp.path() / "out").string();
  const auto r = run_cli("tune " + spec.string() + " -o " + out + " --budget 12 --seed 3 --threads 2 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json printed = nlohmann::json::parse(r.out);
  const nlohmann::json file = nlohmann::json::parse(testing::read_file(tmp.path() / "out" / "gains.json"));
  EXPECT_EQ(printed, file);
  EXPECT_EQ(file["seed"], 3);
  EXPECT_EQ(file["threads"], 2);
  EXPECT_LE(file["evaluations"].get<long>(), 12);
  EXPECT_TRUE(file["controller"]["command_filter"].contains("frequency"));
  const std::string csv = testing::read_file(tmp.path() / "out" / "history.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), file["evaluations"].get<long>() + 1);
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(std::filesystem::exists(tmp.path() / "out" / "convergence.png"));
  }
  // Not a terminal: no progress updates, only the summary line.
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  EXPECT_NE(r.err.find("tune: cost"), std::string::npos) << r.err;
  // The gains are usable at once.
  const auto sim = run_cli("simulate " + spec.string() + " --scenario short-I --gains " + out + "/gains.json -o " +
                           (tmp.path() / "sim").string());
  EXPECT_EQ(sim.code, 0) << sim.err;
}

TEST(TuneCommand, QuietPrintsNothing) {
  TempDir tmp;
  const auto spec = tmp.write("short.yaml", testing::short_spec_yaml("  ipopt: false\n"));
  const auto r = run_cli("tune " + spec.string() + " -o " + (tmp.path() / "out").string() + " --budget 4 --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, "");
}

TEST(TuneCommand, BadSettingsExitTwoNamingTheKeyAndWriteNothing) {
  TempDir tmp;
  const auto spec = tmp.write("short.yaml", testing::short_spec_yaml());
  const std::string out = (tmp.path() / "out").string();
  auto r = run_cli("tune " + spec.string() + " -o " + out + " --budget 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--budget"), std::string::npos) << r.err;
  r = run_cli("tune " + spec.string() + " -o " + out + " --threads -1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--threads"), std::string::npos) << r.err;
  r = run_cli("tune " + spec.string() + " -o " + out + " --seed -1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--seed"), std::string::npos) << r.err;
  const auto bad = tmp.write("bad.yaml", testing::short_spec_yaml("  parameters: [k, k_bs]\n"));
  r = run_cli("tune " + bad.string() + " -o " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("tuning.parameters"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(TuneCommand, NoStableGainsExitOneAndLeaveNoOutput) {
  TempDir tmp;
  const auto spec = tmp.write("unstable.yaml", testing::short_spec_yaml("  budget: 6\n" + testing::unstable_bounds_yaml()));
  const std::string out = (tmp.path() / "out").string();
  const auto r = run_cli("tune " + spec.string() + " -o " + out + " -q");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("tuning"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(TuneCommand, ABuildWithoutMpiRefusesToRunUnderALauncher) {
#ifdef ROTORFORGE_TEST_HAVE_MPI
  GTEST_SKIP() << "built with MPI: tune runs under mpirun (tune_mpi_ranks_match_one_process)";
#else
  TempDir tmp;
  const auto spec = tmp.write("short.yaml", testing::short_spec_yaml());
  const std::string out = (tmp.path() / "out").string();
  const auto r = testing::run_cli_command("OMPI_COMM_WORLD_SIZE=3 OMPI_COMM_WORLD_RANK=0 " + std::string(ROTORFORGE_EXE) +
                                          " tune " + spec.string() + " -o " + out + " --budget 2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("built without MPI"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("whole tuning"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
#endif
}

}  // namespace
}  // namespace rotorforge
