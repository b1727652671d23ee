#pragma once
// `ssmc evaluate`: any method of the cell-kind registry that plays episodes — a scripted policy
// (kind `policy`) or a trained agent loaded from a folder of `ssmc train` (kind `drl`, option
// `checkpoint`) — judged on the fixed evaluation seeds, as one cell with option evaluation_seeds.
// Its rows are those a sweep stores for a cell of the same kind, name, options and seed.
// Agents trained on the Pendulum-v1 check environment are not methods of the comparison: their
// front holds the mean return only (a learner diagnostic).
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "ssmc/pareto/front.hpp"
#include "ssmc/scenario.hpp"

namespace ssmc::experiments {

struct EvaluateRequest {
  std::string checkpoint;  // a folder written by ssmc train (DIR/best, DIR/checkpoint), or
  std::string policy;      // a scripted policy of the policy kind
  std::string scenario;    // scenario file of a policy (default: the embedded defaults)
  std::size_t episodes = 10;
};

struct Evaluated {
  std::string method;  // the algorithm or policy
  std::string environment = "ssmc";
  pareto::Front front;                        // one row per weight (weight-conditioned: 11)
  std::map<std::string, double> metrics;      // the cell's metrics (ssmc only)
  std::vector<std::string> trajectories_csv;  // one per evaluation episode (ssmc only)
};

// Throws std::invalid_argument for a missing source, zero episodes, an unknown policy or a folder
// that is not a checkpoint, naming the value and the rule.
Evaluated evaluate_method(const EvaluateRequest& request);

// Throws std::invalid_argument, starting with `where` and naming both hashes, when `scenario`
// (read from `file`, empty: the default scenario) is not the scenario the agent of a checkpoint's
// trainer.json (`state`) was trained on: its recorded scenario_hash. Checkpoints written before
// it was recorded are not checked.
void check_trained_scenario(const nlohmann::json& state, const Scenario& scenario,
                            const std::string& where, const std::string& file);

}  // namespace ssmc::experiments
