#pragma once
// The options of a drl cell itself, declared once (describe): its training budget, evaluation
// and checkpoint, and the shortcuts that studies sweep (the hyper-parameter study's learning_rate,
// hidden_width, soft_update). Every other agent field is the `agent` table, which the agent's own
// declaration reads (drl/agent_config.hpp). This part needs no LibTorch, so that `ssmc`, which
// hands drl cells to ssmc-drl, checks a study's drl options too.
#include <cstddef>
#include <string>
#include <vector>

#include "ssmc/experiments/cell_kinds.hpp"
#include "ssmc/parameter_table.hpp"

namespace ssmc::experiments::detail {

struct DrlCellOptions {
  std::size_t episodes = 2000;
  std::size_t evaluation_every = 80;
  std::size_t evaluation_episodes = 5;
  // Model selection as `ssmc train` does it: the snapshot with the best score on this many
  // held-out validation episodes is the one evaluated on the cell's seed (0: the final agent).
  std::size_t validation_episodes = 20;
  std::size_t evaluation_seeds = 0;
  std::string checkpoint;
  // Shortcuts onto the agent's fields, which a cell sets only when it gives them; the defaults
  // and ranges shown are the agent's (a test holds them equal to AgentConfig::describe).
  double learning_rate = 3e-3;  // both the actor's and the critics'
  double actor_learning_rate = 3e-3;
  double critic_learning_rate = 3e-3;
  std::size_t hidden_width = 128;
  double soft_update = 0.005;
  bool weight_conditioned = false;
  double weight = 0.5;  // tau_1 of Eq. 19; not given: equal weights
  void describe(FieldList& fields);
};

// The declaration as the registry's option list, with the `agent` table.
std::vector<OptionSpec> drl_cell_option_specs();

}  // namespace ssmc::experiments::detail
