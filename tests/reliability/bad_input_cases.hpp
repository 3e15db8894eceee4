// The bad inputs of docs/bad-input.md, one case per table row (the `case` column is the
// name). Each case writes its files into a fresh folder, runs `rotorforge` once and states
// what the CLI contract (ARCHITECTURE.md) requires: the exit code, the file, line and field
// that stderr names, and no output left behind.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace rotorforge::testing {

struct BadInputCase {
  std::string name;
  // rotorforge's arguments; {dir} is the case's folder, {out} = {dir}/out (never created).
  std::string args;
  // Files written into {dir} before the run: name, content.
  std::vector<std::pair<std::string, std::string>> files;
  int exit_code;
  // Each must appear in stderr, e.g. "bad.yaml:2: vehicle.mass" (file:line: field).
  std::vector<std::string> names;
  // A command that must be listed by `rotorforge --help` for the case to run (its row in
  // docs/bad-input.md says "pending <command>" until it is); "" for the built-in commands.
  std::string needs = "";
  // Extra preparation of {dir} (e.g. a design.json derived from a generated one); may be null.
  void (*prepare)(const std::filesystem::path& dir) = nullptr;
};

const std::vector<BadInputCase>& bad_input_cases();

}  // namespace rotorforge::testing
