#pragma once
// The two programs of a build with LibTorch (docs/experiments.md, "Two programs"): `ssmc` links
// no LibTorch, so that every command that neither trains nor runs an agent starts in
// milliseconds, and it hands the work that needs the deep-RL part, with the same arguments, to
// `ssmc-drl` beside it. The subcommand decides from its parsed command line before anything
// starts: before a database is opened and before MPI_Init, since a process that has called
// MPI_Init cannot become another MPI program (the ranks of `mpirun ssmc sweep` hand over each on
// its own, as the command line says the same to every rank).
#include <string>

namespace ssmc::cli {

class Launcher {
 public:
  // `deep_rl_program`: the file name of the program beside this one that has the deep-RL part;
  // empty where this program has it (ssmc-drl) or the build has none.
  Launcher(char** argv, std::string deep_rl_program);

  // Whether this program hands deep-RL work over (it lacks the deep-RL part).
  bool hands_over() const { return !program_.empty(); }
  const std::string& program() const { return program_; }
  // Replaces this process by the deep-RL program, with this process's arguments. Throws
  // std::runtime_error naming the program when it cannot be started.
  [[noreturn]] void hand_over() const;

 private:
  char** argv_;
  std::string program_;
};

}  // namespace ssmc::cli
