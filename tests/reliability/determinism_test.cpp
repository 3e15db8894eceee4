// Determinism: the same command on the same input gives the same bytes. Runs of scenario
// III (seeded band-limited noise) and of `compare`, tuning with one and with two threads
// (gains.json equal apart from the run's wall time and thread count), and code generation
// (design.json and the header).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_runner.hpp"
#include "tests/reliability/small_design_spec.hpp"

namespace rotorforge::testing {
namespace {

namespace fs = std::filesystem;

// File name -> content of every regular file of a folder.
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) out[e.path().filename().string()] = read_file(e.path());
  return out;
}

void expect_same_files(const fs::path& a, const fs::path& b) {
  const auto ca = contents(a), cb = contents(b);
  ASSERT_FALSE(ca.empty());
  ASSERT_EQ(ca.size(), cb.size());
  for (const auto& kv : ca) {
    const auto it = cb.find(kv.first);
    ASSERT_NE(it, cb.end()) << kv.first;
    EXPECT_TRUE(kv.second == it->second) << kv.first << " differs between two identical runs";
  }
}

TEST(Determinism, SimulateScenarioThreeWithNoiseIsByteIdentical) {
  // GIVEN scenario III (noise seeded from the spec) WHEN simulated twice
  TempDir d;
  for (const char* run : {"a", "b"}) {
    const CliResult r = run_cli("-q simulate --scenario paper-III -o " + d.str() + "/" + run);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  // THEN trace.csv and metrics.json are the same bytes
  expect_same_files(d.path() / "a", d.path() / "b");
  EXPECT_NE(read_file(d.path() / "a/trace.csv").find("\n"), std::string::npos);
}

TEST(Determinism, CompareIsByteIdenticalIncludingPlots) {
  // GIVEN the noisy scenario and a fault scenario WHEN compared twice
  TempDir d;
  for (const char* run : {"a", "b"}) {
    const CliResult r = run_cli("-q compare --scenario paper-III --scenario takeoff-step-fault -o " + d.str() + "/" + run);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  // THEN every file (tables, traces, metrics, plots) is the same bytes
  expect_same_files(d.path() / "a", d.path() / "b");
}

nlohmann::json without_run_fields(nlohmann::json j) {
  // The wall time and the thread count describe the run, not the result.
  j.erase("wall_time_s");
  j.erase("threads");
  return j;
}

TEST(Determinism, TuneGivesTheSameGainsWithOneAndTwoThreads) {
  // GIVEN a small tuning problem WHEN tuned with 1 thread, 2 threads, and 2 threads again
  TempDir d;
  const fs::path spec = d.write("small.yaml", with_paper_vehicle(kSmallDesignSpec));
  for (const char* run : {"t1", "t2", "t2b"}) {
    const std::string threads = run[1] == '1' ? "1" : "2";
    const CliResult r = run_cli("-q tune " + spec.string() + " --threads " + threads + " -o " + d.str() + "/" + run);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  // THEN gains.json agrees in everything but the run's wall time and thread count
  const auto g1 = nlohmann::json::parse(read_file(d.path() / "t1/gains.json"));
  const auto g2 = nlohmann::json::parse(read_file(d.path() / "t2/gains.json"));
  const auto g2b = nlohmann::json::parse(read_file(d.path() / "t2b/gains.json"));
  EXPECT_EQ(without_run_fields(g1).dump(2), without_run_fields(g2).dump(2));
  EXPECT_EQ(without_run_fields(g2).dump(2), without_run_fields(g2b).dump(2));
  // AND the history of every evaluation is the same bytes
  EXPECT_EQ(read_file(d.path() / "t1/history.csv"), read_file(d.path() / "t2/history.csv"));
  EXPECT_EQ(g1["evaluations"], g2["evaluations"]);
}

TEST(Determinism, GenerateGivesTheSameDesignAndHeader) {
  ASSERT_TRUE(command_available("generate")) << "this build has no generate command";
  // GIVEN the built-in paper spec (with its observer) WHEN generated twice
  TempDir d;
  for (const char* run : {"a", "b"}) {
    const CliResult r = run_cli("-q generate -o " + d.str() + "/" + run);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  // THEN design.json and the header are the same bytes
  expect_same_files(d.path() / "a", d.path() / "b");
  EXPECT_TRUE(fs::exists(d.path() / "a/design.json"));
  // AND rendering the header again from the saved design.json gives the same header
  const CliResult redo = run_cli("-q generate " + d.str() + "/a/design.json -o " + d.str() + "/redo");
  ASSERT_EQ(redo.code, 0) << redo.err;
  for (const auto& kv : contents(d.path() / "redo"))
    EXPECT_TRUE(kv.second == read_file(d.path() / "a" / kv.first)) << kv.first << " differs when rendered from design.json";
}

TEST(Determinism, DesignGivesTheSameDesignAndHeader) {
  ASSERT_TRUE(command_available("design")) << "this build has no design command";
  TempDir d;
  const fs::path spec = d.write("small.yaml", with_paper_vehicle(kSmallDesignSpec));
  for (const char* run : {"a", "b"}) {
    const CliResult r = run_cli("-q design " + spec.string() + " -o " + d.str() + "/" + run);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const auto ca = contents(d.path() / "a"), cb = contents(d.path() / "b");
  ASSERT_TRUE(ca.count("design.json"));
  for (const auto& kv : ca) {
    if (kv.first.size() < 5 || (kv.first.substr(kv.first.size() - 5) != ".json" && kv.first.substr(kv.first.size() - 4) != ".hpp"))
      continue;  // reports and plots may carry the run's timing
    ASSERT_TRUE(cb.count(kv.first)) << kv.first;
    if (kv.first == "gains.json") {
      EXPECT_EQ(without_run_fields(nlohmann::json::parse(kv.second)).dump(),
                without_run_fields(nlohmann::json::parse(cb.at(kv.first))).dump());
    } else {
      EXPECT_TRUE(kv.second == cb.at(kv.first)) << kv.first << " differs between two identical runs";
    }
  }
}

}  // namespace
}  // namespace rotorforge::testing
