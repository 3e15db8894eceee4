// The generated header's text: deterministic bytes, the banner, self-containedness, and
// loud failures from the real renderer.
#include <regex>

#include <gtest/gtest.h>

#include "codegen/amalgamate.hpp"
#include "codegen/design_file.hpp"
#include "codegen/embedded_files.hpp"
#include "codegen/fnv1a.hpp"
#include "codegen/generate.hpp"
#include "codegen/render_header.hpp"
#include "codegen/strict_template.hpp"
#include "design/common/errors.hpp"
#include "design/common/version.hpp"
#include "tests/cli/cli_runner.hpp"

namespace rotorforge::codegen {
namespace {

// The design the build generated paper_double.hpp from (examples/paper.yaml with the
// overrides of tests/codegen/CMakeLists.txt).
Design paper_double_design() {
  Design d = design_from_spec_as_written(spec::load_spec(ROTORFORGE_SOURCE_DIR "/examples/paper.yaml"));
  apply_overrides(d, CodegenOverrides{"paper_double", "double", "paper_double.hpp"});
  return d;
}

TEST(HeaderText, RegeneratingGivesIdenticalBytes) {
  // GIVEN the header the build generated with the rotorforge tool
  const std::string built = testing::read_file(PAPER_DOUBLE_HEADER);
  ASSERT_FALSE(built.empty());
  // WHEN the same design is rendered again, twice, in this process
  const Design d = paper_double_design();
  const std::string first = render_header(d, "paper.yaml").text;
  const std::string second = render_header(d, "paper.yaml").text;
  // THEN all three are the same bytes
  EXPECT_EQ(first, second);
  EXPECT_EQ(first, built);
}

TEST(HeaderText, TheHeaderRenderedFromDesignJsonEqualsTheOneFromTheSpec) {
  // The build rendered paper_double.hpp from the spec and again from the design.json the
  // first run wrote (gen_paper_redo): design.json holds the whole design.
  EXPECT_EQ(testing::read_file(PAPER_REDO_HEADER), testing::read_file(PAPER_DOUBLE_HEADER));
  const Design from_file = read_design_json(testing::read_file(PAPER_DOUBLE_DESIGN), PAPER_DOUBLE_DESIGN);
  EXPECT_EQ(render_header(from_file, "design.json").text, testing::read_file(PAPER_DOUBLE_HEADER));
}

TEST(HeaderText, CommentsDescribeTheDesignsValuesNotTheToolsDefaultsOrHistory) {
  // GIVEN a design whose vehicle values are the user's own
  spec::Spec s = spec::load_spec_text("vehicle:\n  preset: paper\n  max_rotor_speed: 0\n  rotor_inertia: 4.0e-5\n  translational_drag: [0.2, 0.2, 0.3]\n", "user.yaml");
  const std::string h = render_header(design_from_spec_as_written(s), "user.yaml").text;
  // THEN no comment calls them the ERRATA's defaults
  EXPECT_EQ(h.find("ERRATA default"), std::string::npos);
  EXPECT_NE(h.find("J_r of one rotor [kg m^2]"), std::string::npos);
  // and the amalgamated runtime carries no note on how the tool's starting gains were chosen
  EXPECT_EQ(h.find("Starting gains"), std::string::npos);
  EXPECT_EQ(h.find("a grid over c in"), std::string::npos);
}

TEST(HeaderText, BannerNamesTheSpecHashAndToolVersionAndHasNoTimestamp) {
  const std::string h = testing::read_file(PAPER_DOUBLE_HEADER);
  const std::string banner = h.substr(0, h.find("#ifndef"));
  EXPECT_NE(banner.find("DO NOT EDIT"), std::string::npos);
  EXPECT_NE(banner.find(hash_hex(fnv1a64(testing::read_file(ROTORFORGE_SOURCE_DIR "/examples/paper.yaml")))), std::string::npos);
  EXPECT_NE(banner.find(std::string("rotorforge ") + kVersion), std::string::npos);
  EXPECT_FALSE(std::regex_search(h, std::regex(R"(\b20[0-9][0-9]-[01][0-9]-[0-3][0-9]\b|\b[0-2][0-9]:[0-5][0-9]:[0-5][0-9]\b)")));
  // The gains are documented with their unit and meaning.
  EXPECT_NE(banner.find("c = [12.5, 12.5, 5.5] [1/s]"), std::string::npos) << banner;
  EXPECT_NE(banner.find("kStatusRotorSaturated = 1u << 0"), std::string::npos);
}

TEST(HeaderText, IsSelfContained) {
  const std::string h = testing::read_file(PAPER_DOUBLE_HEADER);
  EXPECT_EQ(h.find("#include \""), std::string::npos);
  const std::regex include("#include <([^>]+)>");
  for (auto it = std::sregex_iterator(h.begin(), h.end(), include); it != std::sregex_iterator(); ++it) {
    const std::string inc = (*it)[1];
    EXPECT_TRUE(inc == "cmath" || inc == "cstdint" || inc == "cstddef" || inc == "limits") << inc;
  }
  // Only the generated header's own guard remains: one #ifndef, one #define, no runtime guard.
  auto occurrences = [&](const std::string& s) {
    int n = 0;
    for (std::size_t p = h.find(s); p != std::string::npos; p = h.find(s, p + 1)) ++n;
    return n;
  };
  EXPECT_EQ(occurrences("#ifndef"), 1);
  EXPECT_EQ(occurrences("#define"), 1);
  EXPECT_EQ(h.find("ROTORFORGE_RUNTIME_"), std::string::npos);
  EXPECT_NE(h.find("#ifndef ROTORFORGE_GENERATED_paper_double_PAPER_DOUBLE_HPP"), std::string::npos);
}

TEST(HeaderText, ATemplateTagWithoutDataFailsInsteadOfRenderingEmpty) {
  FileSet files = embedded_files();
  files["templates/controller_header.hpp.in"] += "// {{no_such_value}}\n";
  try {
    render_header(paper_double_design(), "paper.yaml", files);
    FAIL() << "rendered a template with a tag that has no value";
  } catch (const TemplateError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_value"), std::string::npos) << e.what();
  }
}

TEST(HeaderText, ARuntimeHeaderOffTheGuardPatternStopsGeneration) {
  FileSet files = embedded_files();
  std::string& mixer = files["runtime/mixer.hpp"];
  mixer.replace(mixer.find("#define ROTORFORGE_RUNTIME_MIXER_HPP"), 36, "#define ROTORFORGE_MIXER");
  EXPECT_THROW(render_header(paper_double_design(), "paper.yaml", files), AmalgamationError);
}

TEST(HeaderText, AnObserverThatFailedItsCertificateIsNotGenerated) {
  Design d = paper_double_design();
  ASSERT_TRUE(d.observer.has_value());
  d.observer->certificate["passed"] = false;
  EXPECT_THROW(render_header(d, "paper.yaml"), NoSolution);
}

TEST(HeaderText, BadGeneratedTextInputsAreInputErrorsNamingTheField) {
  for (const auto& [field, value] : std::vector<std::pair<std::string, std::string>>{
           {"codegen.namespace", "2x"}, {"codegen.header", "../evil.hpp"}, {"codegen.scalar", "int"}}) {
    Design d = paper_double_design();
    (field == "codegen.namespace" ? d.codegen.name_space : field == "codegen.header" ? d.codegen.header : d.codegen.scalar) = value;
    try {
      render_header(d, "paper.yaml");
      ADD_FAILURE() << field << " = " << value << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field);
    }
  }
}

}  // namespace
}  // namespace rotorforge::codegen
