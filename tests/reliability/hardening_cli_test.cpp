// Hardening of the CLI against hostile specs and environments (docs/bad-input.md, classes 1,
// 2, 3, 5 and 7): each class is fed several generated variants, not only one example, and
// every variant must give exit 2, an error naming the rule, and no file anywhere.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_runner.hpp"

namespace rotorforge::testing {
namespace {

namespace fs = std::filesystem;

// YAML double-quoted scalar of arbitrary bytes (escapes make control characters explicit).
std::string yaml_quoted(const std::string& s) {
  static const char* kHex = "0123456789abcdef";
  std::string o = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      o += "\\x";
      o += kHex[c >> 4];
      o += kHex[c & 15];
    } else {
      o += static_cast<char>(c);
    }
  }
  return o + "\"";
}

std::string shell_quoted(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

// Gnuplot and shell payloads behind each separator that ends a line of a generated file.
std::vector<std::string> injected_texts(const std::string& marker) {
  std::vector<std::string> out;
  for (const char* sep : {"\n", "\r", "\r\n", "\x0b", "\x0c", "\x1b", "\t", "\x7f"})
    for (const std::string& payload :
         {"system \"touch " + marker + "\"", "! touch " + marker, "`touch " + marker + "`"})
      out.push_back(std::string("x") + sep + payload);
  return out;
}

// GIVEN a scenario name or description that would end a line of the gnuplot script and run
// a command WHEN the spec is checked, compared or designed THEN it is refused at load (exit 2,
// naming the key) and the command never runs.
TEST(GeneratedText, ControlCharactersInScenarioNamesAndDescriptionsAreRefusedAtLoad) {
  TempDir d;
  const std::string marker = d.str() + "/ran";
  int n = 0;
  for (const std::string& text : injected_texts(marker)) {
    for (const char* key : {"name", "description"}) {
      const std::string body = std::string(key) == "name"
                                   ? "scenarios:\n  - name: " + yaml_quoted(text) + "\n    base: paper-I\n    duration: 1\n"
                                   : "scenarios:\n  - name: s\n    base: paper-I\n    duration: 1\n    description: " +
                                         yaml_quoted(text) + "\n";
      const fs::path spec = d.write("inj" + std::to_string(n++) + ".yaml", body);
      for (const std::string& cmd : {std::string("spec --check "), std::string("-q compare --scenario s -o " + d.str() + "/out ")}) {
        const CliResult r = run_cli(cmd + spec.string());
        EXPECT_EQ(r.code, 2) << cmd << " with " << key << " " << yaml_quoted(text) << "\n" << r.err;
        EXPECT_NE(r.err.find(std::string("scenarios[].") + key), std::string::npos) << r.err;
      }
    }
  }
  EXPECT_FALSE(fs::exists(marker)) << "a command embedded in a spec ran";
  EXPECT_FALSE(fs::exists(d.path() / "out"));
}

// GIVEN a design.json whose strings that the header prints in comments (tool_version, the
// observer's model) hold a line break, a backslash that splices lines, or code WHEN generate
// renders it THEN exit 2 naming the field, and no header exists.
TEST(GeneratedText, DesignJsonStringsThatReachHeaderCommentsAreValidated) {
  TempDir d;
  ASSERT_EQ(run_cli("-q generate -o " + d.str() + "/gen").code, 0);
  const nlohmann::ordered_json base = nlohmann::ordered_json::parse(read_file(d.path() / "gen/design.json"));
  ASSERT_TRUE(base.contains("observer"));
  int n = 0;
  for (const std::string& text : {std::string("0.1.0\n#error injected"), std::string("0.1.0\\"), std::string("0.1.0\r"),
                                  std::string("x */ int y; /*"), std::string("")}) {
    for (const char* field : {"tool_version", "observer.model"}) {
      nlohmann::ordered_json j = base;
      if (std::string(field) == "tool_version") j["tool_version"] = text;
      else j["observer"]["model"] = text;
      const std::string file = "edited" + std::to_string(n++) + ".json";
      d.write(file, j.dump(2));
      const CliResult r = run_cli("-q generate " + d.str() + "/" + file + " -o " + d.str() + "/out");
      EXPECT_EQ(r.code, 2) << field << " = " << yaml_quoted(text) << "\n" << r.err;
      EXPECT_NE(r.err.find(file + ": " + field), std::string::npos) << r.err;
    }
  }
  EXPECT_FALSE(fs::exists(d.path() / "out"));
}

// GIVEN scenario names that are paths (relative, absolute, hidden, with separators) WHEN
// compare runs THEN each is refused and nothing is written outside (or inside) -o.
TEST(OutputPaths, ScenarioNamesThatArePathsAreRefusedAndNothingLandsOutsideTheOutputFolder) {
  TempDir d;
  fs::create_directories(d.path() / "a/b");
  const std::string before = d.listing();
  const std::vector<std::string> names = {"../../victim", "../victim", "..", ".", ".hidden", "a/b", "/tmp/victim",
                                          d.str() + "/victim", "x/../../y", "-rf", "x y", "x\\y", "x:y", "x*",
                                          std::string(65, 'n')};
  for (const std::string& name : names) {
    const fs::path spec = d.write("a/b/s.yaml", "scenarios:\n  - name: " + yaml_quoted(name) + "\n    base: paper-I\n    duration: 1\n");
    const CliResult r = run_cli("-q compare " + spec.string() + " -o " + d.str() + "/a/b/out");
    EXPECT_EQ(r.code, 2) << name << "\n" << r.err;
    EXPECT_NE(r.err.find("scenarios[].name"), std::string::npos) << r.err;
  }
  fs::remove(d.path() / "a/b/s.yaml");
  EXPECT_EQ(d.listing(), before);
}

// GIVEN an output folder holding symbolic links named like the files compare writes, which
// point outside it WHEN compare succeeds THEN the links are replaced by the files and the
// files they pointed to are untouched.
TEST(OutputPaths, SymbolicLinksInTheOutputFolderAreReplacedNeverWrittenThrough) {
  TempDir d;
  const fs::path victim = d.write("victim.txt", "precious\n");
  const fs::path spec = d.write("s.yaml", "scenarios:\n  - name: s\n    base: paper-I\n    duration: 1\n"
                                          "simulation:\n  window: [0.2, 1.0]\n");
  fs::create_directories(d.path() / "out");
  for (const char* f : {"s_bsmc.csv", "s_backstepping.csv", "compare.md", "metrics.json"})
    fs::create_symlink(victim, d.path() / "out" / f);
  const CliResult r = run_cli("-q compare " + spec.string() + " --scenario s -o " + d.str() + "/out");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_file(victim), "precious\n");
  for (const char* f : {"s_bsmc.csv", "s_backstepping.csv", "compare.md", "metrics.json"}) {
    EXPECT_FALSE(fs::is_symlink(d.path() / "out" / f)) << f;
    EXPECT_TRUE(fs::is_regular_file(d.path() / "out" / f)) << f;
  }
}

// GIVEN step counts beyond the limits in every way they can arise WHEN simulate loads the
// spec THEN exit 2 naming the limit, at once (no allocation, no hour-long run).
TEST(ResourceLimits, StepCountsBeyondTheLimitsAreRefusedBeforeAnyRun) {
  struct Variant { std::string yaml, field, limit; };
  std::vector<Variant> v;
  for (const char* step : {"1e-300", "1e-12", "1e-9", "1e-7"})
    v.push_back({"simulation:\n  step: " + std::string(step) + "\n  duration: 20\n", "simulation.step", "kMaxStepsPerRun"});
  for (const char* dur : {"100000", "50000", "20000"})
    v.push_back({"simulation:\n  step: 0.0001\ncontroller:\n  sample_period: 0.001\nscenarios:\n  - name: long\n    base: paper-I\n"
                 "    duration: " + std::string(dur) + "\n", "scenarios[].duration", "kMaxStepsPerRun"});
  for (int n : {5, 8}) {
    std::string y = "simulation:\n  trace_period: 0.1\nscenarios:\n";
    for (int i = 0; i < n; ++i) y += "  - name: s" + std::to_string(i) + "\n    base: paper-I\n    duration: 90000\n";
    v.push_back({y, "scenarios", "kMaxStepsPerSpec"});
  }
  for (const char* tp : {"0.001", "0.005"})
    v.push_back({"simulation:\n  trace_period: " + std::string(tp) + "\nscenarios:\n  - name: long\n    base: paper-I\n"
                 "    duration: 99000\n", "simulation.trace_period", "kMaxTraceRows"});
  for (const char* budget : {"10000000", "5000000"})
    v.push_back({"tuning:\n  budget: " + std::string(budget) + "\n  monte_carlo: 100\n", "tuning.budget", "kMaxTuningSteps"});
  TempDir d;
  int n = 0;
  for (const Variant& x : v) {
    const fs::path spec = d.write("s" + std::to_string(n++) + ".yaml", x.yaml);
    const CliResult r = run_cli("-q simulate " + spec.string() + " -o " + d.str() + "/out");
    EXPECT_EQ(r.code, 2) << x.yaml << r.err;
    EXPECT_NE(r.err.find(x.field), std::string::npos) << x.yaml << r.err;
    EXPECT_NE(r.err.find(x.limit), std::string::npos) << x.yaml << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(d.path() / "out"));
}

TEST(ResourceLimits, BudgetOptionHasTheSpecsUpperBound) {
  TempDir d;
  for (const char* b : {"10000001", "99999999", "9223372036854775807"}) {
    const CliResult r = run_cli(std::string("-q tune --budget ") + b + " -o " + d.str() + "/out");
    EXPECT_EQ(r.code, 2) << b << r.err;
    EXPECT_NE(r.err.find("--budget"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(d.path() / "out"));
}

// GIVEN inputs too large or endless (a large file, /dev/zero, a FIFO fed without end) WHEN
// read THEN exit 2 naming the size limit, after reading at most the limit.
TEST(ResourceLimits, OversizedAndEndlessInputsAreRefusedNamingTheLimit) {
  TempDir d;
  auto sparse = [&](const std::string& name, long bytes) {
    const fs::path p = d.path() / name;
    std::ofstream(p) << "";
    fs::resize_file(p, static_cast<std::uintmax_t>(bytes));
    return p.string();
  };
  const std::string oversized_spec = sparse("big.yaml", (1L << 20) + 1);
  const std::string oversized_csv = sparse("U.csv", (64L << 20) + 1);
  const std::string oversized_json = sparse("design.json", (16L << 20) + 1);
  const std::string fifo = (d.path() / "fifo.yaml").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  struct Variant { std::string cmd, limit; };
  const std::vector<Variant> v = {
      {"simulate " + oversized_spec, "kMaxSpecBytes"},
      {"simulate /dev/zero", "kMaxSpecBytes"},
      {"spec --check /dev/zero", "kMaxSpecBytes"},
      {"simulate --controller openloop --inputs " + oversized_csv, "kMaxCsvBytes"},
      {"simulate --controller openloop --inputs /dev/zero", "kMaxCsvBytes"},
      {"generate " + oversized_json, "kMaxDesignJsonBytes"},
      {"simulate --gains /dev/zero", "kMaxDesignJsonBytes"},
      {"simulate " + fifo, "kMaxSpecBytes"}};
  for (const Variant& x : v) {
    // A FIFO fed without end: the writer holds it open read-write, so it never blocks and
    // never ends by itself; it is stopped after the command.
    const bool feed = x.cmd.find("fifo") != std::string::npos;
    const bool writes = x.cmd.rfind("spec ", 0) != 0;
    const std::string run =
        "timeout 60 " + std::string(ROTORFORGE_EXE) + " -q " + x.cmd + (writes ? " -o " + d.str() + "/out" : "");
    const std::string cmd = feed ? "yes 'a: b' 3<>" + fifo + " >&3 & Y=$!; " + run + "; rc=$?; kill $Y; exit $rc" : run;
    const CliResult r = run_cli_command(cmd);
    EXPECT_EQ(r.code, 2) << x.cmd << r.err;
    EXPECT_NE(r.err.find(x.limit), std::string::npos) << x.cmd << r.err;
  }
  EXPECT_FALSE(fs::exists(d.path() / "out"));
  // A FIFO nobody writes reads as empty at once instead of blocking the command.
  const CliResult empty = run_cli_command("timeout 60 " + std::string(ROTORFORGE_EXE) + " spec --check " + fifo);
  EXPECT_NE(empty.code, 124) << "reading a FIFO without a writer blocked";
}

TEST(ResourceLimits, ObserverStateCountIsBoundedBeforeTheSolve) {
  TempDir d;
  for (int n : {17, 24, 40}) {
    auto rows = [&](int r, int c, double diag) {
      std::string s = "[";
      for (int i = 0; i < r; ++i) {
        s += i ? ", [" : "[";
        for (int j = 0; j < c; ++j) s += std::string(j ? ", " : "") + (i == j ? std::to_string(diag) : "0");
        s += "]";
      }
      return s + "]";
    };
    const fs::path spec = d.write("o.yaml", "observer:\n  model: custom\n  A: " + rows(n, n, -1) + "\n  B: " + rows(n, 1, 1) +
                                                "\n  C: " + rows(n, n, 1) + "\n  E: " + rows(n, 1, 1) + "\n");
    const CliResult r = run_cli("lmi " + spec.string() + " -o " + d.str() + "/out");
    EXPECT_EQ(r.code, 2) << n << r.err;
    EXPECT_NE(r.err.find("observer.A"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("kMaxObserverStates"), std::string::npos) << r.err;
    // The same bound for matrices given to lmi --check.
    d.write("check.json", "{\"A\": " + rows(n, n, -1) + ", \"C\": " + rows(n, n, 1) + ", \"E\": " + rows(n, 1, 1) + "}");
    const CliResult c = run_cli("lmi --check " + d.str() + "/check.json");
    EXPECT_EQ(c.code, 2) << n << c.err;
    EXPECT_NE(c.err.find("check.json: A"), std::string::npos) << c.err;
    EXPECT_NE(c.err.find("kMaxObserverStates"), std::string::npos) << c.err;
  }
  EXPECT_FALSE(fs::exists(d.path() / "out"));
}

// GIVEN namespaces that are macros, library names, predefined platform macros or reserved
// identifiers WHEN generate runs THEN exit 2 naming the namespace and nothing is written.
TEST(GeneratedCode, NamespacesThatAreMacrosLibraryOrReservedNamesAreRefused) {
  TempDir d;
  const std::vector<std::string> names = {"NULL",  "INFINITY", "NAN",    "M_PI",  "errno",  "linux",   "unix",
                                          "size_t", "uint32_t", "main",  "std",   "sqrt",   "isnan",   "assert",
                                          "_Upper", "_lower",   "a__b",  "__x",   "x__",    "offsetof", "EOF"};
  for (const std::string& ns : names) {
    const fs::path spec = d.write("n.yaml", "codegen:\n  namespace: \"" + ns + "\"\n");  // quoted: NULL is not null
    const CliResult r = run_cli("-q generate " + spec.string() + " -o " + d.str() + "/out");
    EXPECT_EQ(r.code, 2) << ns << r.err;
    EXPECT_NE(r.err.find("codegen.namespace"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("`" + ns + "`"), std::string::npos) << r.err;
    const CliResult o = run_cli("-q generate --namespace " + shell_quoted(ns) + " -o " + d.str() + "/out");
    EXPECT_EQ(o.code, 2) << ns << o.err;
    EXPECT_NE(o.err.find("--namespace"), std::string::npos) << o.err;
  }
  EXPECT_FALSE(fs::exists(d.path() / "out"));
}

// GIVEN numbers that float cannot hold (underflow to 0 or a subnormal, overflow) WHEN the
// header is generated as float THEN exit 2 naming the key and the value; as double it is fine.
TEST(GeneratedCode, NumbersThatUnderflowOrOverflowFloatAreRefusedNamingTheValue) {
  TempDir d;
  struct Variant { std::string yaml, field, value; };
  const std::vector<Variant> v = {
      {"vehicle:\n  thrust_coefficient: 1e-50\n", "vehicle.thrust_coefficient", "1e-50"},
      {"vehicle:\n  drag_torque_coefficient: 1e-40\n", "vehicle.drag_torque_coefficient", "1e-40"},
      {"vehicle:\n  rotor_inertia: 1e-45\n", "vehicle.rotor_inertia", "1e-45"},
      {"vehicle:\n  translational_drag: [0, 3e-39, 0]\n", "vehicle.translational_drag[1]", "3e-39"},
      {"controller:\n  boundary_layer: 1e-300\n", "controller.boundary_layer", "1e-300"},
  };
  for (const Variant& x : v) {
    const fs::path spec = d.write("f.yaml", x.yaml + "codegen:\n  scalar: float\n");
    const CliResult r = run_cli("-q generate " + spec.string() + " -o " + d.str() + "/out");
    EXPECT_EQ(r.code, 2) << x.yaml << r.err;
    EXPECT_NE(r.err.find(x.field), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(x.value), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("underflows float"), std::string::npos) << r.err;
    // The same through --scalar float on a double spec; as double it generates.
    const fs::path dbl = d.write("g.yaml", x.yaml);
    const CliResult o = run_cli("-q generate " + dbl.string() + " --scalar float -o " + d.str() + "/out");
    EXPECT_EQ(o.code, 2) << x.yaml << o.err;
    EXPECT_NE(o.err.find(x.field), std::string::npos) << o.err;
    EXPECT_EQ(run_cli("-q generate " + dbl.string() + " -o " + d.str() + "/double").code, 0) << x.yaml;
  }
  EXPECT_FALSE(fs::exists(d.path() / "out"));
}

// GIVEN a duplicated key at any depth of the built-in spec's layout WHEN loaded THEN exit 2
// naming the file, the line of the second key and the key path.
TEST(SilentAcceptance, DuplicateKeysAnywhereAreRefusedWithBothLines) {
  TempDir d;
  struct Variant { std::string yaml; int line; std::string field; };
  const std::vector<Variant> v = {
      {"vehicle:\n  mass: 2\n  mass: 3\n", 3, "vehicle.mass"},
      {"vehicle:\n  mass: 2\nvehicle:\n  mass: 3\n", 3, "vehicle"},
      {"controller:\n  c: [1, 1, 1]\n  k: [2, 2, 2]\n  c: [3, 3, 3]\n", 4, "controller.c"},
      {"controller:\n  command_filter:\n    frequency: 50\n    frequency: 60\n", 4, "controller.command_filter.frequency"},
      {"scenarios:\n  - name: a\n    duration: 2\n    duration: 3\n", 4, "scenarios[].duration"},
      {"observer:\n  model: takeoff\n  gamma: 3\n  gamma: 4\n", 4, "observer.gamma"},
      {"tuning: {budget: 3, budget: 4}\n", 1, "tuning.budget"},
  };
  for (const Variant& x : v) {
    const fs::path spec = d.write("dup.yaml", x.yaml);
    const CliResult r = run_cli("spec --check " + spec.string());
    EXPECT_EQ(r.code, 2) << x.yaml << r.err;
    EXPECT_NE(r.err.find("dup.yaml:" + std::to_string(x.line) + ": " + x.field), std::string::npos) << x.yaml << r.err;
    EXPECT_NE(r.err.find("duplicate key"), std::string::npos) << r.err;
  }
}

TEST(SilentAcceptance, ASecondYamlDocumentIsRefused) {
  TempDir d;
  for (const std::string& y : {std::string("vehicle:\n  mass: 2\n---\nvehicle:\n  mass: 3\n"),
                               std::string("---\nvehicle:\n  mass: 2\n---\n"), std::string("{}\n---\n{}\n"),
                               std::string("vehicle:\n  mass: 2\n...\n---\ncolour: red\n")}) {
    const fs::path spec = d.write("docs.yaml", y);
    const CliResult r = run_cli("spec --check " + spec.string());
    EXPECT_EQ(r.code, 2) << y << r.err;
    EXPECT_NE(r.err.find("docs.yaml:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("second YAML document"), std::string::npos) << y << r.err;
  }
}

// GIVEN a gains file with a key no reader applies, or a design.json WHEN given to --gains
// THEN exit 2 naming the key (a misspelt gain would otherwise be ignored silently).
TEST(SilentAcceptance, GainsFilesWithUnusedContentAreRefused) {
  TempDir d;
  struct Variant { std::string json, field; };
  const std::vector<Variant> v = {
      {R"({"controller": {"c": [1, 1, 1], "rh0": [1, 1, 1, 1, 1, 1]}})", "controller.rh0"},
      {R"({"controller": {"gains": {"c": {"value": [1, 1, 1]}}}})", "controller.gains"},
      {R"({"controller": {"command_filter": {"frequency": 40, "damping": 0.7}}})", "controller.command_filter.damping"},
      {R"({"format": "rotorforge-design", "controller": {"gains": {}}})", "format"},
  };
  for (const Variant& x : v) {
    d.write("g.json", x.json);
    const CliResult r = run_cli("-q simulate --gains " + d.str() + "/g.json -o " + d.str() + "/out");
    EXPECT_EQ(r.code, 2) << x.json << r.err;
    EXPECT_NE(r.err.find("g.json: " + x.field), std::string::npos) << x.json << r.err;
  }
  // A design.json that the tool wrote itself, given to --gains.
  ASSERT_EQ(run_cli("-q generate -o " + d.str() + "/gen").code, 0);
  const CliResult r = run_cli("-q simulate --gains " + d.str() + "/gen/design.json -o " + d.str() + "/out");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("would go unused"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d.path() / "out"));
}

// GIVEN a metrics window outside the run WHEN simulate flies that one run THEN exit 2; WHEN
// compare tabulates it THEN the table says "not measured" with the reason, never "nan".
TEST(SilentAcceptance, AWindowOutsideTheRunIsAnErrorOrNotMeasuredNeverNaN) {
  TempDir d;
  for (const char* window : {"[5, 20]", "[3, 4]", "[1.5, 100]"}) {
    const fs::path spec = d.write("w.yaml", std::string("simulation:\n  window: ") + window +
                                                "\nscenarios:\n  - name: s\n    duration: 1\n"
                                                "    reference: {type: hover, point: [0, 0, 1]}\n");
    const CliResult r = run_cli("-q simulate " + spec.string() + " --scenario s -o " + d.str() + "/out");
    EXPECT_EQ(r.code, 2) << window << r.err;
    EXPECT_NE(r.err.find("simulation.window"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d.path() / "out"));
    const CliResult c = run_cli("-q compare " + spec.string() + " --scenario s -o " + d.str() + "/cmp");
    ASSERT_EQ(c.code, 0) << c.err;
    EXPECT_NE(c.out.find("not measured"), std::string::npos) << c.out;
    EXPECT_NE(c.out.find("lies outside the run"), std::string::npos) << c.out;
    EXPECT_EQ(c.out.find("nan"), std::string::npos) << c.out;
    EXPECT_EQ(read_file(d.path() / "cmp/compare.md").find("nan"), std::string::npos);
    const std::string metrics = read_file(d.path() / "cmp/metrics.json");
    EXPECT_NE(metrics.find("\"measured\": false"), std::string::npos) << metrics;
    fs::remove_all(d.path() / "cmp");
  }
}

}  // namespace
}  // namespace rotorforge::testing
