// The `lmi` command's functions: design to observer.json, and --check of a file.
#include "design/cli/lmi_command.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>
#include <fstream>
#include <nlohmann/json.hpp>

#include "design/cli/lmi_heartbeat.hpp"
#include "design/common/errors.hpp"
#include "design/common/output_dir.hpp"
#include "design/lmi/builtin_models.hpp"

namespace rotorforge::cli {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("rotorforge_lmi_" + name);
  fs::remove_all(d);
  return d;
}

TEST(LmiCommand, DesignWritesObserverJsonThatChecksOut) {
  const fs::path dir = fresh_dir("design");
  ::testing::internal::CaptureStderr();
  const int code = run_lmi_design(observer::takeoff_problem(), dir.string(), false);
  const std::string err = ::testing::internal::GetCapturedStderr();
  ASSERT_EQ(code, 0) << err;
  EXPECT_NE(err.find("solved in"), std::string::npos);
  EXPECT_NE(err.find("certificate: passed"), std::string::npos);
  // Only the finished file is left behind.
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) files.push_back(e.path().filename().string());
  EXPECT_EQ(files, std::vector<std::string>{"observer.json"});
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(run_lmi_check((dir / "observer.json").string(), false), 0);
  ::testing::internal::GetCapturedStderr();
}

TEST(LmiCommand, CheckNamesTheFailingConditionOfACorruptedFile) {
  const fs::path dir = fresh_dir("corrupt");
  ::testing::internal::CaptureStderr();
  ASSERT_EQ(run_lmi_design(observer::takeoff_problem(), dir.string(), false), 0);
  ::testing::internal::GetCapturedStderr();
  nlohmann::json j;
  std::ifstream(dir / "observer.json") >> j;
  j.erase("L");
  j["Y"][0][0] = -j["Y"][0][0].get<double>();  // flip the sign of one gain
  std::ofstream(dir / "bad.json") << j.dump();
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(run_lmi_check((dir / "bad.json").string(), true), 1);
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("FAILED at lyapunov_51"), std::string::npos) << err;
  EXPECT_EQ(nlohmann::json::parse(out)["first_failure"], "lyapunov_51");
}

TEST(LmiCommand, InfeasibleProblemExitsOneAndWritesNothing) {
  const fs::path dir = fresh_dir("infeasible");
  observer::ObserverProblem p = observer::takeoff_problem();
  p.C = Eigen::MatrixXd(1, 2);
  p.C << 0.0, 1.0;  // altitude not measured: undetectable
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(run_lmi_design(p, dir.string(), false), 1);
  EXPECT_NE(::testing::internal::GetCapturedStderr().find("detectable"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "observer.json"));
}

TEST(LmiCommand, JsonStdoutPrintsTheDesign) {
  const fs::path dir = fresh_dir("stdout");
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  ASSERT_EQ(run_lmi_design(observer::takeoff_printed_problem(), dir.string(), true), 0);
  const std::string out = ::testing::internal::GetCapturedStdout();
  ::testing::internal::GetCapturedStderr();
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["model"], "takeoff-printed");
  EXPECT_TRUE(j["certificate"]["passed"].get<bool>());
}

// GIVEN an output folder that another writer holds WHEN lmi -o writes there THEN a clear
// input error before any solve, and the other writer's staging is untouched (lmi uses the
// same OutputDir as every command).
TEST(LmiCommand, OutputFolderHeldByAnotherWriterIsRefused) {
  const fs::path dir = fresh_dir("locked");
  OutputDir other(dir.string());
  try {
    run_lmi_design(observer::takeoff_problem(), dir.string(), false, true);
    FAIL() << "lmi wrote into a folder another command holds";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "-o");
    EXPECT_NE(std::string(e.what()).find("another rotorforge command"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(other.staging()));
  EXPECT_FALSE(fs::exists(dir / "observer.json"));
}

// GIVEN a solve longer than the heartbeat's first interval WHEN it runs THEN progress lines
// with the elapsed time and the solver calls appear on stderr; a quiet one prints none.
TEST(LmiCommand, LongSolvesPrintProgress) {
  ::testing::internal::CaptureStderr();
  {
    LmiHeartbeat beat("lmi", 40, true, 0.05, 0.05);
    const observer::DesignOptions o = beat.options();
    o.on_solve(3, 0.1);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("lmi: still solving the observer LMI (40 states)"), std::string::npos) << err;
  EXPECT_NE(err.find("3 solver calls so far"), std::string::npos) << err;
  ::testing::internal::CaptureStderr();
  {
    LmiHeartbeat quiet("lmi", 40, false, 0.01, 0.01);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST(LmiCommand, MalformedCheckFileIsAnInputError) {
  const fs::path dir = fresh_dir("malformed");
  fs::create_directories(dir);
  std::ofstream(dir / "x.json") << R"({"model": "takeoff", "P": [[1, 0], [0, 1]]})";
  try {
    run_lmi_check((dir / "x.json").string(), false);
    FAIL() << "a file without F was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "F");
  }
}

}  // namespace
}  // namespace rotorforge::cli
