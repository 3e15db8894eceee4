// `rotorforge generate` as a user runs it: SPEC -> design.json + header, DESIGN -> header,
// and bad inputs rejected with exit 2 and nothing written.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_runner.hpp"

namespace rotorforge::testing {
namespace {

namespace fs = std::filesystem;
const std::string kPaper = ROTORFORGE_SOURCE_DIR "/examples/paper.yaml";

TEST(GenerateCli, SpecGivesDesignJsonAndHeaderAndTheDesignGivesTheSameHeaderBack) {
  TempDir dir;
  // GIVEN the paper spec WHEN generating from it
  const CliResult a = run_cli("-q generate " + kPaper + " -o " + dir.str() + "/a");
  ASSERT_EQ(a.code, 0) << a.err;
  const std::string header = read_file(dir.path() / "a" / "paper_bsmc.hpp");
  ASSERT_TRUE(fs::exists(dir.path() / "a" / "design.json"));
  EXPECT_NE(header.find("namespace paper_bsmc {"), std::string::npos);
  // THEN generating from the design.json it wrote gives the same bytes, and only the header
  const CliResult b = run_cli("-q generate " + (dir.path() / "a" / "design.json").string() + " -o " + dir.str() + "/b");
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(read_file(dir.path() / "b" / "paper_bsmc.hpp"), header);
  EXPECT_FALSE(fs::exists(dir.path() / "b" / "design.json"));
}

TEST(GenerateCli, ANewNamespaceRenamesADefaultNamedHeaderButNotAChosenOne) {
  TempDir dir;
  // GIVEN the paper spec (namespace paper_bsmc, no codegen.header: paper_bsmc.hpp)
  // WHEN only --namespace is given THEN the header is <namespace>.hpp, as docs/spec.md says
  ASSERT_EQ(run_cli("-q generate " + kPaper + " -o " + dir.str() + "/a --namespace quad").code, 0);
  EXPECT_TRUE(fs::exists(dir.path() / "a" / "quad.hpp"));
  EXPECT_FALSE(fs::exists(dir.path() / "a" / "paper_bsmc.hpp"));
  // and from the design.json it wrote, a further --namespace renames it again
  ASSERT_EQ(run_cli("-q generate " + (dir.path() / "a" / "design.json").string() + " -o " + dir.str() + "/b --namespace other").code, 0);
  EXPECT_TRUE(fs::exists(dir.path() / "b" / "other.hpp"));
  // A header the spec names keeps its name.
  const fs::path spec = dir.write("named.yaml", "vehicle: {preset: paper, max_rotor_speed: 0}\ncodegen:\n  namespace: n1\n  header: fixed.h\n");
  ASSERT_EQ(run_cli("-q generate " + spec.string() + " -o " + dir.str() + "/c --namespace n2").code, 0);
  EXPECT_TRUE(fs::exists(dir.path() / "c" / "fixed.h"));
}

TEST(GenerateCli, OverridesApplyAndADesignIsRecognisedByItsContentToo) {
  TempDir dir;
  ASSERT_EQ(run_cli("-q generate " + kPaper + " -o " + dir.str() + "/a --namespace quad --scalar float --header q.h").code, 0);
  EXPECT_NE(read_file(dir.path() / "a" / "q.h").find("using Scalar = float;"), std::string::npos);
  const nlohmann::json d = nlohmann::json::parse(read_file(dir.path() / "a" / "design.json"));
  EXPECT_EQ(d["codegen"]["namespace"], "quad");
  // A design.json under another name is still read as a design (first character '{').
  fs::copy_file(dir.path() / "a" / "design.json", dir.path() / "saved.design");
  const CliResult r = run_cli("-q generate " + (dir.path() / "saved.design").string() + " -o " + dir.str() + "/b");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_file(dir.path() / "b" / "q.h"), read_file(dir.path() / "a" / "q.h"));
}

TEST(GenerateCli, AMalformedDesignIsRejectedNamingTheFieldAndWritesNothing) {
  TempDir dir;
  ASSERT_EQ(run_cli("-q generate " + kPaper + " -o " + dir.str() + "/a").code, 0);
  nlohmann::ordered_json d = nlohmann::ordered_json::parse(read_file(dir.path() / "a" / "design.json"));
  d["controller"]["gains"]["k"].erase("value");
  const fs::path bad = dir.write("bad.json", d.dump(2));
  const CliResult r = run_cli("generate " + bad.string() + " -o " + dir.str() + "/out");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("controller.gains.k.value"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

TEST(GenerateCli, BadNamespaceOrHeaderNamesExitTwoAndWriteNothing) {
  TempDir dir;
  const std::string before = dir.listing();
  for (const std::string& args : {std::string("--namespace class"), std::string("--namespace 9lives"),
                                  std::string("--header ../escape.hpp"), std::string("--header sub/x.hpp"),
                                  std::string("--header x.cpp"), std::string("--scalar half")}) {
    const CliResult r = run_cli("generate " + kPaper + " -o " + dir.str() + "/out " + args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_EQ(dir.listing(), before) << args;
  }
  // The same from a spec's codegen block.
  const fs::path spec = dir.write("s.yaml", "vehicle: {preset: paper, max_rotor_speed: 0}\ncodegen:\n  namespace: \"not-an-identifier\"\n");
  const CliResult r = run_cli("generate " + spec.string() + " -o " + dir.str() + "/out");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("codegen.namespace"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
  EXPECT_FALSE(fs::exists(dir.path().parent_path() / "escape.hpp"));
}

}  // namespace
}  // namespace rotorforge::testing
