// Every row of docs/bad-input.md, run through the rotorforge executable: the exit code of
// the CLI contract (ARCHITECTURE.md), stderr naming the file, line and field, nothing on
// stdout, and the folder the case ran in left exactly as it was (no partial output). A
// second test keeps the table and the cases in step.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "tests/cli/cli_runner.hpp"
#include "tests/reliability/bad_input_cases.hpp"

namespace rotorforge::testing {

// The case's name, not its bytes, in test names and failure messages (found by ADL, so it
// lives in the case's namespace).
void PrintTo(const BadInputCase& c, std::ostream* os) { *os << c.name; }

namespace {

namespace fs = std::filesystem;

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

class BadInput : public ::testing::TestWithParam<BadInputCase> {};

TEST_P(BadInput, ExitCodeMessageAndNoOutput) {
  const BadInputCase& c = GetParam();
  // Every command is in the build: a row whose command went missing fails rather than skips.
  if (!c.needs.empty()) {
    ASSERT_TRUE(command_available(c.needs)) << "this build has no " << c.needs << " command";
  }
  // GIVEN a folder with an existing file and the case's input files
  TempDir d;
  d.write("keep.txt", "existing output\n");
  for (const auto& f : c.files) d.write(f.first, f.second);
  if (c.prepare) c.prepare(d.path());
  const std::string before = d.listing();
  // WHEN rotorforge runs on them
  const std::string args = replace_all(replace_all(c.args, "{out}", d.str() + "/out"), "{dir}", d.str());
  const CliResult r = run_cli(args);
  // THEN the exit code is the contract's, stderr names file, line and field, stdout is empty
  EXPECT_EQ(r.code, c.exit_code) << "rotorforge " << args << "\n" << r.err;
  for (const std::string& name : c.names) EXPECT_NE(r.err.find(name), std::string::npos) << "missing `" << name << "` in:\n" << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  // AND nothing was written, not even a partial or staging file
  EXPECT_EQ(d.listing(), before) << "the folder changed";
}

INSTANTIATE_TEST_SUITE_P(Table, BadInput, ::testing::ValuesIn(bad_input_cases()),
                         [](const ::testing::TestParamInfo<BadInputCase>& info) { return info.param.name; });

// One row of the Markdown table: | `case` | input | command | exit code | message |
struct Row {
  std::string name;
  int exit_code;
  std::string pending;  // the command of "pending <command>", or ""
};

std::vector<Row> table_rows(const fs::path& markdown) {
  std::ifstream in(markdown);
  std::vector<Row> rows;
  const std::regex row_re(R"(^\|\s*`([A-Za-z0-9]+)`\s*\|(.*)$)");
  const std::regex cells_re(R"(\|\s*([0-9])\s*\|[^|]*\|\s*$)");
  const std::regex pending_re(R"(pending (\w+))");
  for (std::string line; std::getline(in, line);) {
    std::smatch m, e, p;
    if (!std::regex_match(line, m, row_re)) continue;
    Row r{m[1], -1, ""};
    const std::string rest = m[2];
    if (std::regex_search(rest, e, cells_re)) r.exit_code = std::stoi(e[1]);
    if (std::regex_search(rest, p, pending_re)) r.pending = p[1];
    rows.push_back(r);
  }
  return rows;
}

TEST(BadInputTable, EveryRowHasATestAndEveryTestARow) {
  const std::vector<Row> rows = table_rows(fs::path(ROTORFORGE_SOURCE_DIR) / "docs/bad-input.md");
  ASSERT_GE(rows.size(), 25u) << "docs/bad-input.md lists fewer than 25 bad inputs";
  std::map<std::string, const BadInputCase*> cases;
  for (const BadInputCase& c : bad_input_cases()) cases[c.name] = &c;
  std::set<std::string> seen;
  for (const Row& r : rows) {
    EXPECT_TRUE(seen.insert(r.name).second) << "row `" << r.name << "` appears twice";
    const auto it = cases.find(r.name);
    if (it == cases.end()) {
      ADD_FAILURE() << "row `" << r.name << "` of docs/bad-input.md has no test case";
      continue;
    }
    EXPECT_EQ(r.exit_code, it->second->exit_code) << "exit code of row `" << r.name << "`";
    if (!r.pending.empty()) {
      EXPECT_EQ(r.pending, it->second->needs) << "row `" << r.name << "` is pending on another command";
    }
  }
  for (const auto& kv : cases) EXPECT_TRUE(seen.count(kv.first)) << "test case `" << kv.first << "` has no row";
}

}  // namespace
}  // namespace rotorforge::testing
