// The `lmi` command: solve the observer LMI (51) and write observer.json, or certify given
// matrices (`lmi --check FILE.json`). Plain functions; the CLI main parses the options.
#pragma once

#include <string>

#include "design/lmi/observer_problem.hpp"

namespace rotorforge::cli {

// Designs the observer and writes out_dir/observer.json atomically (a temporary name in
// out_dir, then rename). With json_stdout the JSON is also printed to stdout. A short summary
// goes to stderr. Returns 0, or 1 when the LMI has no certified solution (nothing is
// written). Bad input throws InputError (exit 2), including an out_dir that cannot be written.
int run_lmi_design(const observer::ObserverProblem& problem, const std::string& out_dir,
                   bool json_stdout, bool quiet = false);

// Certifies the matrices in json_file. Returns 0 when every condition holds, 1 naming the
// first failing condition on stderr. With json_stdout the certificate is printed to stdout as
// JSON. A malformed file throws InputError.
int run_lmi_check(const std::string& json_file, bool json_stdout);

}  // namespace rotorforge::cli
