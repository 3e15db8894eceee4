// Plots are written whatever the form of the output path: -o relative to the working folder
// (as scripts/main.sh and most users give it) as well as absolute.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "tests/cli/cli_runner.hpp"

namespace rotorforge {
namespace {

using testing::TempDir;

bool have_gnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

TEST(Plots, CompareWithARelativeOutputFolderWritesEveryPlotAndNoWarning) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed (scripts/setup.sh installs it)";
  TempDir tmp;
  const testing::CliResult r = testing::run_cli_in(tmp.path(), "-q compare --scenario paper-I -o out/cmp");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("gnuplot failed"), std::string::npos) << r.err;
  for (const char* png : {"paper-I_tracking.png", "paper-I_path3d.png", "paper-I_controls.png"}) {
    const std::filesystem::path f = tmp.path() / "out" / "cmp" / png;
    ASSERT_TRUE(std::filesystem::exists(f)) << png << " missing; stderr:\n" << r.err;
    EXPECT_GT(std::filesystem::file_size(f), 1000u) << png;
  }
  // The plot scripts are temporary: nothing but the outputs is left in the folder.
  for (const auto& e : std::filesystem::directory_iterator(tmp.path() / "out" / "cmp"))
    EXPECT_NE(e.path().extension(), ".gp") << e.path();
}

}  // namespace
}  // namespace rotorforge
