// The two kinds of failure the CLI distinguishes (ARCHITECTURE.md, exit codes):
//   InputError  -> exit 2: bad input or usage; names the file, line and field.
//   NoSolution  -> exit 1: the problem has no acceptable answer (LMI infeasible,
//                  tuning never stable, certificate failed).
#pragma once

#include <exception>
#include <stdexcept>
#include <string>

namespace rotorforge {

class InputError : public std::runtime_error {
 public:
  // line is 1-based; 0 when the error has no line (a whole file, a command-line option).
  InputError(std::string file, int line, std::string field, const std::string& what)
      : std::runtime_error(format(file, line, field, what)),
        file_(std::move(file)), line_(line), field_(std::move(field)) {}

  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }
  const std::string& field() const noexcept { return field_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& field,
                            const std::string& what) {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (line > 0) s += ":" + std::to_string(line);
    if (!field.empty()) s += ": " + field;
    return s + ": " + what;
  }
  std::string file_;
  int line_;
  std::string field_;
};

class NoSolution : public std::runtime_error {
 public:
  // stage: "lmi", "certificate", "tuning", ...; what: the reason in plain words.
  NoSolution(std::string stage, const std::string& what)
      : std::runtime_error(stage + ": " + what), stage_(std::move(stage)) {}
  const std::string& stage() const noexcept { return stage_; }

 private:
  std::string stage_;
};

// main()'s exit code for a failure caught as e: 2 for an InputError, 1 for a NoSolution, 3 for
// anything else (ranks that must all exit with the failing rank's code agree on it this way).
inline int exit_code_of(const std::exception_ptr& e) noexcept {
  try {
    std::rethrow_exception(e);
  } catch (const InputError&) {
    return 2;
  } catch (const NoSolution&) {
    return 1;
  } catch (...) {
    return 3;
  }
}

}  // namespace rotorforge
