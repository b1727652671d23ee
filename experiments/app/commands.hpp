#pragma once
// The subcommands of the ssmc programs, one registration function per area, each on the functions
// its library exposes. main.cpp registers them in this order, which is the order of `ssmc --help`.
#include <CLI/CLI.hpp>
#include <iosfwd>

namespace ssmc::cli {

class Launcher;

// ssmc::core: `scenario defaults|check` and `simulate`.
void add_core_commands(CLI::App& app);
// ssmc::pareto: `pareto hv` and `pareto compare`, printing to `out` (tests capture it).
void add_pareto_commands(CLI::App& app, std::ostream& out);
// ssmc::solvers: `bound` (`solve` is the experiments', which runs the offline cell kind).
void add_solvers_commands(CLI::App& app);
// ssmc::drl: `train` and `bench inference` (only the program that links LibTorch has them).
void add_drl_commands(CLI::App& app);
// The deep-RL commands as the program without LibTorch lists them: `launcher` starts the
// program that has them before the command line is parsed, so they take no options here.
void add_drl_placeholders(CLI::App& app, const Launcher& launcher);
// ssmc::experiments: `solve`, `evaluate`, `sweep`, `options` and `report`. A sweep or an
// `options` listing that needs the deep-RL part goes to `launcher`'s program before it starts.
void add_experiments_commands(CLI::App& app, const Launcher& launcher);

}  // namespace ssmc::cli
