// Runs the rotorforge executable as a user would, capturing exit code, stdout and stderr.
#pragma once

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace rotorforge::testing {

struct CliResult {
  int code;
  std::string out;
  std::string err;
};

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Runs a shell command line (the rotorforge executable and its arguments) and captures it.
inline CliResult run_cli_command(const std::string& command) {
  static int counter = 0;
  const std::string base = "/tmp/rf-cli-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const std::string cmd = "( " + command + " ) >" + base + ".out 2>" + base + ".err";
  const int status = std::system(cmd.c_str());
  CliResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(base + ".out"), read_file(base + ".err")};
  std::filesystem::remove(base + ".out");
  std::filesystem::remove(base + ".err");
  return r;
}

// args is a shell-quoted argument string.
inline CliResult run_cli(const std::string& args) { return run_cli_command(std::string(ROTORFORGE_EXE) + " " + args); }

// run_cli from the working directory dir, so that relative paths in args resolve there.
inline CliResult run_cli_in(const std::filesystem::path& dir, const std::string& args) {
  return run_cli_command("cd '" + dir.string() + "' && " + std::string(ROTORFORGE_EXE) + " " + args);
}

// Whether `rotorforge --help` lists the command (a row of a table may name the command it needs).
inline bool command_available(const std::string& name) {
  static const std::string help = run_cli("--help").out;
  return help.find("\n  " + name + " ") != std::string::npos;
}

// A fresh, empty temporary folder, removed at the end of the test.
// A spec for a test about something other than the vehicle: the paper's vehicle (no rotor
// limit, as the key table's defaults were) appended after the spec's own lines, so that their
// line numbers stay; a spec that has a `vehicle:` block of its own is returned unchanged.
inline std::string with_paper_vehicle(const std::string& yaml) {
  if (yaml.rfind("vehicle", 0) == 0 || yaml.find("\nvehicle") != std::string::npos) return yaml;
  return (yaml == "{}\n" ? std::string() : yaml) + "vehicle: {preset: paper, max_rotor_speed: 0}\n";
}

class TempDir {
 public:
  TempDir() {
    static int n = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("rf-test-" + std::to_string(::getpid()) + "-" + std::to_string(n++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }
  std::string str() const { return path_.string(); }
  std::filesystem::path write(const std::string& name, const std::string& content) const {
    std::ofstream(path_ / name, std::ios::binary) << content;
    return path_ / name;
  }
  // Names of the entries, sorted, to check that a failed command left the folder as it was.
  std::string listing() const {
    std::string s;
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::recursive_directory_iterator(path_)) names.push_back(e.path().string());
    std::sort(names.begin(), names.end());
    for (const auto& n : names) s += n + "\n";
    return s;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace rotorforge::testing
