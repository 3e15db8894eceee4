#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "design/spec/key_table.hpp"
#include "design/spec/spec.hpp"

namespace rotorforge::spec {
namespace {

TEST(KeyTable, EveryDefaultIsValidForItsKey) {
  // Each default, placed at its key in a spec, loads: the table cannot contradict itself.
  for (const KeyInfo& k : key_table()) {
    if (k.default_yaml.empty() || k.path.find('[') != std::string::npos) continue;
    std::string yaml, indent;
    std::stringstream ss(k.path);
    std::vector<std::string> parts;
    for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
    for (std::size_t i = 0; i < parts.size(); ++i) {
      yaml += indent + parts[i] + ":" + (i + 1 == parts.size() ? " " + k.default_yaml : "") + "\n";
      // Every spec names its vehicle; the key's default goes beside the preset.
      if (i == 0 && parts[0] == "vehicle") yaml += "  preset: paper\n";
      indent += "  ";
    }
    if (parts[0] != "vehicle") yaml = "vehicle: {preset: paper}\n" + yaml;
    EXPECT_NO_THROW(load_spec_text(yaml, "default.yaml")) << k.path << "\n" << yaml;
  }
}

TEST(KeyTable, TunableGainsHaveBoundsInsideTheirValidRange) {
  int n = 0;
  for (const KeyInfo& k : key_table()) {
    if (!k.tunable) continue;
    ++n;
    EXPECT_LT(k.tune_min, k.tune_max) << k.path;
    EXPECT_GT(k.tune_min, 0.0) << k.path << " (searched in log space)";
    EXPECT_FALSE(k.unit.empty() && k.meaning.empty()) << k.path;
  }
  EXPECT_GE(n, 6);
}

TEST(KeyTable, DocsSpecMdMatchesTheTable) {
  std::ifstream f(std::string(ROTORFORGE_SOURCE_DIR) + "/docs/spec.md");
  ASSERT_TRUE(f) << "docs/spec.md is missing; write it with `rotorforge spec --reference > docs/spec.md`";
  std::stringstream ss;
  ss << f.rdbuf();
  EXPECT_EQ(ss.str(), reference_markdown())
      << "docs/spec.md is out of date: regenerate it with `rotorforge spec --reference > docs/spec.md`";
}

TEST(KeyTable, SuggestsCloseNamesOnly) {
  EXPECT_EQ(suggest("mas", {"mass", "gravity"}), "mass");
  EXPECT_EQ(suggest("zzzzzz", {"mass", "gravity"}), "");
}

}  // namespace
}  // namespace rotorforge::spec
