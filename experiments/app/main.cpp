// The ssmc command-line programs. Each area's subcommands are registered here (commands.hpp);
// bad input of any kind ends in one line on stderr naming the field, the value and the rule, and
// exit code 2.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <stdexcept>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "launcher.hpp"

// SSMC_DRL_PROGRAM: the program of the same build that has the deep-RL part, where this one lacks
// it (experiments/CMakeLists.txt).
#if !defined(SSMC_DRL_PROGRAM)
#define SSMC_DRL_PROGRAM ""
#endif

int main(int argc, char** argv) {
  const ssmc::cli::Launcher launcher(argv, SSMC_DRL_PROGRAM);
  CLI::App app{"ssmc: secure satellite-maritime communication with UAV friendly jamming"};
  app.require_subcommand(1);
  ssmc::cli::add_core_commands(app);
  ssmc::cli::add_pareto_commands(app, std::cout);
  ssmc::cli::add_solvers_commands(app);
#if SSMC_APP_WITH_DRL
  ssmc::cli::add_drl_commands(app);
#else
  if (launcher.hands_over()) ssmc::cli::add_drl_placeholders(app, launcher);
#endif
  ssmc::cli::add_experiments_commands(app, launcher);
  ssmc::cli::add_value_checks(app);
  if (const auto unknown = ssmc::cli::unknown_subcommand(app, argc, argv)) {
    std::cerr << "ssmc: error: " << *unknown << "\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    // A subcommand's own exit status, e.g. 130 from `ssmc train` stopped by Ctrl-C after saving
    // its checkpoint.
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "ssmc: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "ssmc: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ssmc: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
