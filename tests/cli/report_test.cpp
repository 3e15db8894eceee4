// report.md, report.html and the figures of `rotorforge design`, read as an engineer reads
// them: every entry of the vehicle's lists, every figure present and loadable.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "tests/cli/cli_runner.hpp"

namespace rotorforge {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

// One design run (no tuning) of a spec with distinct per-axis values, shared by the tests.
class DesignReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    const fs::path spec = dir_->write("v.yaml",
                                      "vehicle:\n  preset: paper\n  max_rotor_speed: 0\n  rotational_drag: [0.011, 0.012, 0.013]\n"
                                      "  translational_drag: [0.021, 0.022, 0.023]\n");
    // --allow-unflyable: the key table's untuned gains do not fly every scenario on clipped
    // rotors; these tests read the report, which says so.
    result_ = new testing::CliResult(
        testing::run_cli("-q design " + spec.string() + " -o " + dir_->str() + "/out --no-tune --allow-unflyable"));
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete result_;
  }
  static fs::path out() { return dir_->path() / "out"; }
  static TempDir* dir_;
  static testing::CliResult* result_;
};
TempDir* DesignReport::dir_ = nullptr;
testing::CliResult* DesignReport::result_ = nullptr;

TEST_F(DesignReport, VehicleTableShowsEveryEntryOfTheDragLists) {
  ASSERT_EQ(result_->code, 0) << result_->err;
  const std::string md = testing::read_file(out() / "report.md");
  EXPECT_NE(md.find("| 0.011, 0.012, 0.013 | 0.021, 0.022, 0.023 |"), std::string::npos) << md.substr(0, 800);
}

TEST_F(DesignReport, HtmlReportIsOneFileWithEveryFigureEmbedded) {
  ASSERT_EQ(result_->code, 0) << result_->err;
  const std::string md = testing::read_file(out() / "report.md");
  const std::string html = testing::read_file(out() / "report.html");
  ASSERT_FALSE(html.empty());
  // The same content: the headings and every figure of report.md, each as a data URI.
  EXPECT_NE(html.find("<h2>Vehicle</h2>"), std::string::npos);
  std::size_t figures = 0;
  for (std::size_t p = md.find("![" ); p != std::string::npos; p = md.find("![", p + 1)) ++figures;
  std::size_t embedded = 0;
  for (std::size_t p = html.find("src=\"data:image/png;base64,"); p != std::string::npos;
       p = html.find("src=\"data:image/png;base64,", p + 1))
    ++embedded;
  EXPECT_GT(figures, 10u);
  EXPECT_EQ(embedded, figures);
  EXPECT_EQ(html.find("src=\"paper-I"), std::string::npos) << "a figure left as a file reference";
}

bool have_chromium() { return std::system("command -v chromium >/dev/null 2>&1") == 0; }

std::string chromium(const fs::path& profile, const std::string& args) {
  return "chromium --headless --no-sandbox --disable-gpu --disable-background-networking --disable-component-update "
         "--disable-sync --no-first-run --user-data-dir='" + profile.string() + "' " + args;
}

TEST_F(DesignReport, HtmlReportOpensInAHeadlessBrowserWithEveryImageLoaded) {
  if (!have_chromium()) GTEST_SKIP() << "chromium is not installed (scripts/setup.sh installs it)";
  ASSERT_EQ(result_->code, 0) << result_->err;
  // GIVEN report.html opened by Chromium from its file (a screenshot of the page)
  const fs::path shot = dir_->path() / "report.png";
  const testing::CliResult s = testing::run_cli_command(
      chromium(dir_->path() / "profile1", "--window-size=1280,2400 --screenshot='" + shot.string() + "' 'file://" +
                                              (out() / "report.html").string() + "'"));
  ASSERT_EQ(s.code, 0) << s.err;
  ASSERT_TRUE(fs::exists(shot));
  EXPECT_GT(fs::file_size(shot), 20000u);
  // WHEN a copy with a probe script is loaded (the report itself carries no script), THEN
  // every image decoded: complete, with a natural width
  std::string probe = testing::read_file(out() / "report.html");
  const std::string script =
      "<script>window.addEventListener('load', function () { var im = Array.from(document.images);"
      " var ok = im.filter(function (i) { return i.complete && i.naturalWidth > 0; }).length;"
      " document.body.setAttribute('data-images', ok + '/' + im.length); });</script>\n</body>";
  probe.replace(probe.rfind("</body>"), 7, script);
  const fs::path probe_file = dir_->write("probe.html", probe);
  const testing::CliResult d = testing::run_cli_command(
      chromium(dir_->path() / "profile2", "--virtual-time-budget=5000 --dump-dom 'file://" + probe_file.string() + "'"));
  ASSERT_EQ(d.code, 0) << d.err;
  const std::size_t at = d.out.find("data-images=\"");
  ASSERT_NE(at, std::string::npos) << d.out.substr(0, 400);
  const std::string counts = d.out.substr(at + 13, d.out.find('"', at + 13) - at - 13);
  const std::string loaded = counts.substr(0, counts.find('/')), total = counts.substr(counts.find('/') + 1);
  EXPECT_EQ(loaded, total) << counts;
  EXPECT_GT(std::stoi(total), 10) << counts;
}

TEST_F(DesignReport, EveryScenarioOfTheReportHasItsFigures) {
  ASSERT_EQ(result_->code, 0) << result_->err;
  for (const char* sc : {"paper-I", "figure8", "waypoint-square", "takeoff-hover-land"})
    for (const char* kind : {"_tracking.png", "_error.png", "_controls.png", "_path3d.png"})
      EXPECT_TRUE(fs::exists(out() / (std::string(sc) + kind))) << sc << kind;
}

}  // namespace
}  // namespace rotorforge
