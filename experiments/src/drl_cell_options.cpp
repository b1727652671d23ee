#include "ssmc/experiments/detail/drl_cell_options.hpp"

#include "ssmc/experiments/detail/cell_options.hpp"

namespace ssmc::experiments::detail {

void DrlCellOptions::describe(FieldList& f) {
  f.count("episodes", episodes, "training episodes", 1);
  f.count("evaluation_every", evaluation_every, "episodes between evaluations", 1);
  f.count("evaluation_episodes", evaluation_episodes, "episodes of each evaluation", 1);
  f.count("validation_episodes", validation_episodes,
          "held-out episodes that choose the best snapshot (0: the final agent)");
  f.count("evaluation_seeds", evaluation_seeds,
          "0: one episode on the cell's seed; n: the row pools n episodes on the seeds "
          "derive_seed(seed, \"evaluation\", k)");
  f.text("checkpoint", checkpoint,
         "a folder of ssmc train (DIR/best or DIR/checkpoint): the agent is loaded, not trained "
         "(empty: trained in the cell)");
  f.positive("learning_rate", learning_rate,
             "agent.actor_learning_rate and agent.critic_learning_rate at once", 1.0);
  f.positive("actor_learning_rate", actor_learning_rate, "agent.actor_learning_rate", 1.0);
  f.positive("critic_learning_rate", critic_learning_rate, "agent.critic_learning_rate", 1.0);
  f.count("hidden_width", hidden_width, "agent.hidden_width", 1, 4096);
  f.positive("soft_update", soft_update, "agent.soft_update", 1.0);
  f.flag("weight_conditioned", weight_conditioned, "agent.weight_conditioned");
  f.real("weight", weight, "tau_1 of Eq. 19: agent.weights = (tau_1, 1 - tau_1)", 0.0, 1.0);
}

std::vector<OptionSpec> drl_cell_option_specs() {
  std::vector<OptionSpec> specs = option_specs<DrlCellOptions>();
  specs.push_back({"agent", OptionType::table,
                   "any field of the agent, key = value (`ssmc options drl` lists them)"});
  return specs;
}

}  // namespace ssmc::experiments::detail
