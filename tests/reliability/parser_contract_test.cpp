// The parsers' contract on arbitrary input (tests/fuzz/fuzz_contract.hpp): a value or an
// InputError naming the file, nothing else. Runs every seed of the fuzz corpora
// (tests/fuzz/corpus/<target>/), every input a fuzzer found a defect with
// (tests/reliability/regressions/<target>/, kept as regression cases), and hand-made inputs
// of the kinds that break parsers: deep nesting, aliases, NUL bytes, non-scalar keys, byte
// order marks, numbers beyond double.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "design/common/errors.hpp"
#include "design/sim/input_replay.hpp"
#include "design/spec/spec.hpp"
#ifdef ROTORFORGE_HAVE_CODEGEN
#include "codegen/design_file.hpp"
#endif
#ifdef ROTORFORGE_HAVE_LMI
#include "design/lmi/observer_yaml.hpp"
#endif

namespace rotorforge::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::string_literals;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Every file of the seed corpus and of the regression folder of `target`.
std::vector<fs::path> inputs_of(const std::string& target) {
  std::vector<fs::path> out;
  for (const fs::path& dir : {fs::path(ROTORFORGE_SOURCE_DIR) / "tests/fuzz/corpus" / target,
                             fs::path(ROTORFORGE_SOURCE_DIR) / "tests/reliability/regressions" / target}) {
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// "" when parse() returned or threw InputError naming `file`; otherwise what escaped.
template <class Parse>
std::string contract_violation(const std::string& file, Parse&& parse) {
  try {
    parse();
  } catch (const InputError& e) {
    return e.file() == file ? "" : "InputError names `" + e.file() + "`, not `" + file + "`";
  } catch (const NoSolution&) {
    return "";
  } catch (const std::exception& e) {
    return std::string("escaped: ") + e.what();
  } catch (...) {
    return "escaped: a non-standard exception";
  }
  return "";
}

std::string load_spec_and_observer(const std::string& text, const std::string& file) {
  return contract_violation(file, [&] {
    const spec::Spec s = spec::load_spec_text(text, file);
#ifdef ROTORFORGE_HAVE_LMI
    // `lmi` and `design` read the observer block after the loader has passed it through.
    (void)observer::observer_problem_from_yaml(s.observer, file);
#else
    (void)s;
#endif
  });
}

TEST(ParserContract, SpecCorpusAndRegressions) {
  std::vector<fs::path> files = inputs_of("spec_loader");
  for (const fs::path& p : inputs_of("observer_block")) files.push_back(p);
  ASSERT_GE(files.size(), 10u);
  for (const fs::path& p : files) EXPECT_EQ(load_spec_and_observer(slurp(p), "fuzz.yaml"), "") << p;
}

TEST(ParserContract, InputCsvCorpusAndRegressions) {
  const std::vector<fs::path> files = inputs_of("input_csv");
  ASSERT_GE(files.size(), 3u);
  for (const fs::path& p : files)
    EXPECT_EQ(contract_violation("fuzz.csv", [&] { (void)sim::parse_input_csv(slurp(p), "fuzz.csv"); }), "") << p;
}

#ifdef ROTORFORGE_HAVE_CODEGEN
TEST(ParserContract, DesignJsonCorpusAndRegressions) {
  const std::vector<fs::path> files = inputs_of("design_json");
  ASSERT_GE(files.size(), 3u);
  for (const fs::path& p : files)
    EXPECT_EQ(contract_violation("fuzz.json", [&] { (void)codegen::read_design_json(slurp(p), "fuzz.json"); }), "")
        << p;
}
#endif

// Hand-made YAML of the kinds that break parsers; each is a value or an InputError.
TEST(ParserContract, HostileYaml) {
  const std::string deep_flow = std::string(20000, '[') + std::string(20000, ']');
  std::string deep_block;
  for (int i = 0; i < 2200; ++i) deep_block += std::string(static_cast<std::size_t>(i), ' ') + "k:\n";
  const std::vector<std::string> texts = {
      deep_flow,
      "vehicle: " + deep_flow + "\n",
      deep_block,
      "a: &a [1, 2, 3]\nvehicle:\n  inertia: *a\n",                         // an alias where a list belongs
      "vehicle: &v {mass: 2}\nplant: *v\n",                                 // an alias of the wrong block
      "vehicle:\n  mass: *missing\n",                                       // an undefined alias
      "? [vehicle]\n: 3\n",                                                 // a sequence as a key
      "? {a: 1}\n: {b: 2}\n",                                               // a map as a key
      "scenarios:\n  - ? [name]\n    : x\n",                                // a non-scalar key in a list item
      "vehicle:\n  mass: 2\0\n  inertia: [1, 1, 1]\n"s,     // a NUL byte
      "\xEF\xBB\xBFvehicle:\n  mass: 2\n",                                  // a byte order mark
      "vehicle:\n  mass: 1e400\n",                                          // beyond double
      "vehicle:\n  mass: 4.9e-324\n",                                       // the smallest subnormal
      "simulation:\n  seed: 18446744073709551616\n",                        // beyond uint64
      "tuning:\n  budget: 1e7\n  threads: -0\n",
      "tuning:\n  bounds:\n    c: [1]\n",                                   // a bound of one number
      "scenarios: {name: x}\n",                                             // a block where a list belongs
      "scenarios:\n  - name: [a, b]\n",                                     // a list as the name
      "scenarios:\n  - name: x\n    fault: {type: steps, times: [], levels: []}\n",
      "scenarios:\n  - name: x\n    noise: {enabled: true, sample_time: 1e-9}\n",
      "observer: [1, 2]\n",
      "observer:\n  ? [A]\n  : 1\n",                                        // a non-scalar key in the observer block
      "observer:\n  model: custom\n  A: [[1, 2], [3]]\n  B: [[0], [1]]\n  C: [[1, 0]]\n  E: [[0], [1]]\n",
      "observer:\n  model: custom\n  A: []\n  B: []\n  C: []\n  E: []\n",
      "observer:\n  gamma: [[1, 2], [3, 4], [5, 6]]\n",
      "observer:\n  pole_region: 3\n",
      "%YAML 1.2\n---\nvehicle: {mass: 2}\n...\n---\nvehicle: {mass: 3}\n",  // two documents
      "!!binary vehicle: 3\n",
      "vehicle: !!map {mass: !!str 2}\n",
      "'\n",
      "{",
      "- - - -\n",
      "\t\tvehicle:\n",
      ",\n", ",a]\n", "]\nvehicle: {}\n", "}\n",                      // stray flow indicators (LoadAll looped)
  };
  for (std::size_t i = 0; i < texts.size(); ++i)
    EXPECT_EQ(load_spec_and_observer(texts[i], "fuzz.yaml"), "") << "text " << i << ": " << texts[i].substr(0, 80);
}

TEST(ParserContract, HostileCsv) {
  const std::vector<std::string> texts = {
      "t,U1,U2,U3,U4\n0,0,0,0,0x1p3\n",                  // hexadecimal floating point
      "t,U1,U2,U3,U4\n0,0,0,0,4.9e-324\n",               // subnormal
      "t,U1,U2,U3,U4\n0,0,0,0,1e-400\n",                 // underflows to 0 (ERANGE)
      "t,U1,U2,U3,U4\n1e308,0,0,0,0\n1.7976931348623157e308,0,0,0,0\n",
      "t,U1,U2,U3,U4\n0,0,0,0,1\0,2\n"s,  // a NUL byte inside a cell
      "t,U1,U2,U3,U4\n0,0,0,0,\n",                        // an empty last cell
      "t,U1,U2,U3,U4,\n",                                 // a trailing comma in the header
      ",,,,\n",
      "t,U1,U2,U3,U4\r\r\n0,0,0,0,1\r\r\n",
      std::string(100000, ','),
      "t,U1,U2,U3,U4\n" + std::string(5000, ' ') + "0,0,0,0,1\n",
  };
  for (std::size_t i = 0; i < texts.size(); ++i)
    EXPECT_EQ(contract_violation("fuzz.csv", [&] { (void)sim::parse_input_csv(texts[i], "fuzz.csv"); }), "")
        << "text " << i;
}

}  // namespace
}  // namespace rotorforge::testing
