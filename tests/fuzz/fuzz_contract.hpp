// What every rotorforge parser promises on arbitrary bytes (ARCHITECTURE.md, CLI contract):
// it returns a value or throws InputError (exit 2) naming the file it was given; NoSolution
// (exit 1) is also part of the contract. Anything else that escapes (std::out_of_range,
// nlohmann::json::type_error, YAML::BadConversion, ...) would reach main() as an internal
// error (exit 3), so it is a defect: it is left uncaught and libFuzzer reports it as a crash.
#pragma once

#include <cstdlib>
#include <string>

#include "design/common/errors.hpp"

namespace rotorforge::fuzz {

// Runs parse(); a contract error is fine, provided an InputError names `file` (the CLI
// prints that name to the user). A violation aborts, which libFuzzer records as a crash.
template <class Parse>
void expect_contract(const std::string& file, Parse&& parse) {
  try {
    parse();
  } catch (const InputError& e) {
    if (e.file() != file) std::abort();
  } catch (const NoSolution&) {
  }
}

}  // namespace rotorforge::fuzz
