// The ssmc command-line program. Each area registers its subcommands; bad input of any kind ends
// in one line on stderr naming the field, the value and the rule, and exit code 2.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <stdexcept>
#if defined(SSMC_DRL_PROGRAM)
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string_view>
#endif

#include "cli_checks.hpp"
#include "core_cli.hpp"
#if SSMC_HAVE_PARETO_CLI
#include "ssmc/pareto/cli.hpp"
#endif
#if SSMC_HAVE_SOLVERS_CLI
#include "ssmc/solvers/cli.hpp"
#endif
#if SSMC_HAVE_DRL_CLI
#include "ssmc/drl/cli.hpp"
#endif
#if SSMC_HAVE_EXPERIMENTS_CLI
#include "ssmc/experiments/cell_kinds.hpp"
#include "ssmc/experiments/cli.hpp"
#endif

#if defined(SSMC_DRL_PROGRAM)
namespace {

// `ssmc` links no LibTorch, so that every command that does not train or run an agent starts in
// milliseconds (docs/experiments.md, "Two programs"). Work that needs the deep-RL part goes, with
// the same arguments, to the program beside it that has it. Returns only when that fails.
int hand_over(const std::string& program, char** argv) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::filesystem::path target =
      (error ? std::filesystem::path(argv[0]).parent_path() : self.parent_path()) / program;
  std::cout.flush();
  std::cerr.flush();
  ::execv(target.c_str(), argv);
  std::cerr << "ssmc: error: this command needs the deep-RL program " << target.string()
            << " (it links LibTorch; ssmc does not), which could not be started: "
            << std::strerror(errno) << "\n";
  return 1;
}

// Commands that always need the deep-RL part: training, its benchmarks, judging a checkpoint, and
// MPI sweeps (handed over before MPI_Init, since a rank cannot start another program after it).
bool needs_deep_rl(int argc, char** argv) {
  if (argc < 2) return false;
  const std::string_view command = argv[1];
  auto has = [&](std::string_view flag) {
    for (int i = 2; i < argc; ++i) {
      const std::string_view arg = argv[i];
      if (arg == flag ||
          (arg.starts_with(flag) && arg.size() > flag.size() && arg[flag.size()] == '='))
        return true;
    }
    return false;
  };
  return command == "train" || command == "bench" ||
         (command == "evaluate" && has("--checkpoint")) || (command == "sweep" && has("--mpi"));
}

}  // namespace
#endif

int main(int argc, char** argv) {
#if defined(SSMC_DRL_PROGRAM)
  if (needs_deep_rl(argc, argv)) return hand_over(SSMC_DRL_PROGRAM, argv);
#endif
  CLI::App app{"ssmc: secure satellite-maritime communication with UAV friendly jamming"};
  app.require_subcommand(1);
  ssmc::cli::add_core_cli(app);
#if SSMC_HAVE_PARETO_CLI
  ssmc::pareto::add_cli(app);
#endif
#if SSMC_HAVE_SOLVERS_CLI
  ssmc::solvers::add_cli(app);
#endif
#if SSMC_HAVE_DRL_CLI
  ssmc::drl::add_cli(app);
#elif defined(SSMC_DRL_PROGRAM)
  // Listed in --help; needs_deep_rl() hands them over before parsing.
  app.add_subcommand("train", "train a deep-RL agent (runs " SSMC_DRL_PROGRAM ")");
  app.add_subcommand("bench", "timings (runs " SSMC_DRL_PROGRAM ")");
#endif
#if SSMC_HAVE_EXPERIMENTS_CLI
  ssmc::experiments::add_cli(app);
#endif
  ssmc::cli::add_value_checks(app);
  if (const auto unknown = ssmc::cli::unknown_subcommand(app, argc, argv)) {
    std::cerr << "ssmc: error: " << *unknown << "\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
#if defined(SSMC_DRL_PROGRAM) && SSMC_HAVE_EXPERIMENTS_CLI
  } catch (const ssmc::experiments::KindInOtherProgram& e) {
    // A sweep or evaluation whose cells need the deep-RL kind; nothing was written yet (studies
    // are expanded before a database is opened).
    return hand_over(e.program, argv);
#endif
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
