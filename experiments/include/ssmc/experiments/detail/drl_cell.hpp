#pragma once
// The `drl` cell kind: a deep-RL agent of ssmc::drl trained on the environment of the cell's grid
// point, then played (deterministic actions) on the realisation of the cell's seed.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ssmc/experiments/cell.hpp"
#include "ssmc/experiments/cell_result.hpp"

namespace ssmc::experiments::detail {

std::vector<std::string> drl_algorithm_names();
// The agent's fields (AgentConfig::describe) with the defaults a drl cell starts from, as the
// Markdown table of the `agent` option.
std::string drl_agent_option_tables();

// Training: `episodes` episodes on seeds derive_seed(cell seed, "train-episode", k), evaluated
// every `evaluation_every` episodes on the trainer's fixed evaluation seeds (the same for every
// cell, so curves compare across solvers). The result holds
//   evaluations   — (episode, step, f1, f2) of every evaluation: the convergence curves;
//   curves        — training_return and evaluation_return per episode, scalarised with the
//                   reporting weight (the cell's weight, 0.5/0.5 by default), plus the played
//                   episode's secrecy and energy per slot;
//   metrics       — those of every played episode (f1, f2, violations, ...), the decision latency,
//                   scalarised_return, train_episodes, train_steps, train_s;
//   front         — the played episode's point; a weight-conditioned agent plays tau_1 = 0, 0.1,
//                   ..., 1 and the front holds every point;
//   trajectory    — the played episode at the reporting weight.
// With option `checkpoint` (a folder of `ssmc train`), the agent is loaded instead: no training
// curves, train_steps and selected_at_env_steps from its trainer.json. With `evaluation_seeds`,
// the row pools that many episodes (episode_metrics.hpp, played_result).
CellResult run_drl_cell(const Cell& cell);
// The options of a drl cell as the cell would read them (std::invalid_argument naming the option);
// the sweep calls it for every variant before any cell runs.
void check_drl_cell(const Cell& cell);
// The trainer.json of a checkpoint folder, refused (std::invalid_argument naming the option) when
// it is missing or damaged, holds an agent of another algorithm than the cell's or of another
// environment than ssmc.
nlohmann::json checkpoint_state(const Cell& cell, const std::filesystem::path& folder);

}  // namespace ssmc::experiments::detail
