#pragma once
// The deep-RL subcommands of the `ssmc` program:
//   ssmc train --algo transsac|sac|td3|ddpg|ppo [--env ssmc|pendulum] [--scenario F] --steps N
//              --seed S --out DIR [--resume] [--weight tau1 | --weight-conditioned] [--set k=v]...
// (`ssmc evaluate` of a checkpoint is a cell of the experiments' registry: experiments/cli.hpp.)
//   ssmc bench inference --checkpoint DIR [--decisions N]        (decision latency, one thread)
#include <CLI/CLI.hpp>

namespace ssmc::drl {

void add_cli(CLI::App& app);

}  // namespace ssmc::drl
