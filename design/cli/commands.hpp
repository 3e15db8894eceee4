// The rotorforge subcommands. Each register_* adds one subcommand to the app and sets its
// callback; callbacks throw InputError (exit 2) or NoSolution (exit 1), and main maps them.
#pragma once

#include <CLI/CLI.hpp>

namespace rotorforge::cli {

struct GlobalOptions {
  bool quiet = false;
};

void register_simulate(CLI::App& app, GlobalOptions& g);
void register_compare(CLI::App& app, GlobalOptions& g);
void register_spec(CLI::App& app, GlobalOptions& g);
void register_lmi(CLI::App& app, GlobalOptions& g);
void register_tune(CLI::App& app, GlobalOptions& g);
void register_generate(CLI::App& app, GlobalOptions& g);
void register_design(CLI::App& app, GlobalOptions& g);
void register_verify(CLI::App& app, GlobalOptions& g);

}  // namespace rotorforge::cli
