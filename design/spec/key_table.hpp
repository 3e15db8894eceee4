// The one table of spec keys: type, default, bounds, unit and meaning of every key the
// loader accepts. The loader validates against it, the tuner takes its gain bounds from it,
// the generated header's comments and docs/spec.md are written from it (a test checks that
// docs/spec.md matches `rotorforge spec --reference`).
#pragma once

#include <string>
#include <vector>

namespace rotorforge::spec {

enum class KeyType {
  kNumber,      // a finite real
  kInteger,     // a whole number
  kBool,
  kString,      // with `choices` when it is an enumeration
  kNumberList,  // `size` entries (0: any), each within the bounds
  kStringList,
  kNumberRows,  // a list of rows, each a list of numbers within the bounds (`size`: row length, 0: any)
  kBlock,       // a map of further keys
  kList,        // a list of maps whose keys are `<path>[].<key>`
  kOpaque       // a block validated by its own layer (observer:)
};

struct KeyInfo {
  std::string path;          // "vehicle.mass", "scenarios[].name"
  KeyType type;
  std::string default_yaml;  // default as YAML text ("" = none / required in its block)
  bool required = false;     // a physical vehicle key: given, or taken from vehicle.preset
  double min = -1e300;       // numeric bounds for every entry
  double max = 1e300;
  bool min_exclusive = false;
  int size = 0;              // for lists
  std::string choices;       // "sign|saturation|tanh"
  std::string unit;
  std::string meaning;
  // Gains the tuner may search, in log space, within [tune_min, tune_max] (per entry).
  bool tunable = false;
  double tune_min = 0, tune_max = 0;
};

const std::vector<KeyInfo>& key_table();
// nullptr when the path is not in the table.
const KeyInfo* find_key(const std::string& path);
// "" when x lies within the key's bounds; otherwise the message the loader and every other
// reader of the key give: "value <shown> is outside [min, max] <unit>".
std::string bounds_violation(const KeyInfo& k, double x, const std::string& shown);
// The known children of a block path ("" for the top level), for "did you mean".
std::vector<std::string> child_keys(const std::string& block_path);
// Closest known name by edit distance, or "" when nothing is close.
std::string suggest(const std::string& word, const std::vector<std::string>& candidates);
// The Markdown reference (docs/spec.md) written from the table.
std::string reference_markdown();

}  // namespace rotorforge::spec
