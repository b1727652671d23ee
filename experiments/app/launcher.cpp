#include "launcher.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <system_error>

#include "commands.hpp"

namespace ssmc::cli {

Launcher::Launcher(char** argv, std::string deep_rl_program)
    : argv_(argv), program_(std::move(deep_rl_program)) {}

void Launcher::hand_over() const {
  // The program beside this one's own file (not beside argv[0], which a PATH lookup leaves bare).
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::filesystem::path target =
      (error ? std::filesystem::path(argv_[0]).parent_path() : self.parent_path()) / program_;
  std::cout.flush();
  std::cerr.flush();
  ::execv(target.c_str(), argv_);
  const int why = errno;
  throw std::runtime_error(
      "this command needs the deep-RL program " + target.string() +
      " (it links LibTorch; ssmc does not), which could not be started: " + std::strerror(why));
}

void add_drl_placeholders(CLI::App& app, const Launcher& launcher) {
  const std::string runs = " (runs " + launcher.program() + ")";
  for (const auto& [name, description] :
       {std::pair<std::string, std::string>{"train", "train a deep-RL agent"},
        {"bench", "timings"}}) {
    CLI::App* command = app.add_subcommand(name, description + runs);
    // Every word after the name, --help included, is the deep-RL program's to read.
    command->set_help_flag();
    command->prefix_command();
    command->allow_extras();
    command->callback([&launcher] { launcher.hand_over(); });
  }
}

}  // namespace ssmc::cli
