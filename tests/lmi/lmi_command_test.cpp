// The `lmi` command's functions: design to observer.json, and --check of a file.
#include "design/cli/lmi_command.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "design/common/errors.hpp"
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
