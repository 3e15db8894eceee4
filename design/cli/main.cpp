// rotorforge <command> [SPEC] [options]: the CLI contract of ARCHITECTURE.md.
// Exit codes: 0 success; 1 the problem has no acceptable answer; 2 bad input or usage.
#include <cstdio>
#include <exception>
#include <iostream>

#include "design/cli/commands.hpp"
#include "design/cli/completion_command.hpp"
#include "design/cli/did_you_mean_cli.hpp"
#include "design/common/errors.hpp"
#include "design/common/output_dir.hpp"
#include "design/common/version.hpp"
#include "design/verify/launcher_env.hpp"

int main(int argc, char** argv) {
  using namespace rotorforge;
  // Before any thread starts: SIGINT/SIGTERM/SIGHUP leave no staging folder (output_dir.hpp).
  install_output_signal_handling();
  CLI::App app{"rotorforge: design, tune and generate robust backstepping sliding-mode quadrotor "
               "controllers (Chen et al., IEEE TIE 2016)"};
  app.set_version_flag("--version", std::string("rotorforge ") + kVersion + " (git " + kGitRevision + ")");
  app.require_subcommand(1);
  cli::GlobalOptions g;
  app.add_flag("-q,--quiet", g.quiet, "Print no progress lines");
  cli::register_simulate(app, g);
  cli::register_compare(app, g);
  cli::register_spec(app, g);
#ifdef ROTORFORGE_HAVE_LMI_COMMAND
  cli::register_lmi(app, g);
#endif
#ifdef ROTORFORGE_HAVE_TUNE_COMMAND
  cli::register_tune(app, g);
#endif
#ifdef ROTORFORGE_HAVE_GENERATE_COMMAND
  cli::register_generate(app, g);
#endif
#ifdef ROTORFORGE_HAVE_DESIGN_COMMAND
  cli::register_design(app, g);
#endif
#ifdef ROTORFORGE_HAVE_VERIFY_COMMAND
  cli::register_verify(app, g);
#endif
  cli::register_completion(app);  // last: it lists the commands registered before it
  // A mistyped command would otherwise only be "A subcommand is required".
  if (const std::string msg = cli::unknown_command_message(app, argc, argv); !msg.empty()) {
    std::cerr << "rotorforge: " << msg << "\n";
    return 2;
  }
  // Under an MPI launcher the ranks run the same steps, so bad input and a problem without
  // an answer stop every rank alike: the first rank says so, once (the exit codes stay).
  const bool speaks = verify::launcher_env().rank == 0;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a command that already explained its outcome on stderr
  } catch (const CLI::ParseError& e) {
    std::cerr << "rotorforge: " << e.what() << "\n" << cli::unknown_option_hints(app)
              << "(run `rotorforge --help` or `rotorforge <command> --help`)\n";
    return 2;
  } catch (const InputError& e) {
    if (speaks) std::cerr << "rotorforge: error: " << e.what() << "\n";
    return 2;
  } catch (const NoSolution& e) {
    if (speaks) std::cerr << "rotorforge: no acceptable answer: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "rotorforge: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
