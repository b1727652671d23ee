#pragma once
// What a finished cell hands to the result store (docs/experiments.md, "Database schema").
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ssmc/pareto/front.hpp"

namespace ssmc::experiments {

// A named series, e.g. the secrecy rate per slot or the reward per training episode.
struct Curve {
  std::string name;
  std::string x_name;  // "slot", "episode", "step"
  std::vector<double> x, y;
};

// One evaluation of a learning agent during training (docs/model.md: both steps and episodes).
struct EvaluationPoint {
  std::int64_t episode = 0;
  std::int64_t step = 0;
  double f1_secrecy_bps_hz = 0.0;
  double f2_energy_j = 0.0;
};

struct CellResult {
  std::map<std::string, double> metrics;  // scalar results by name (docs list them per kind)
  std::vector<Curve> curves;
  std::vector<EvaluationPoint> evaluations;
  std::optional<pareto::Front> front;  // the SSMC front (f1 maximised, f2 minimised)
  std::string trajectory_csv;          // ssmc::trajectory_csv of the run's played episode
  // A cell that plays several episodes (option evaluation_seeds): one trajectory per episode, in
  // seed order, for `ssmc evaluate --trajectories`; sweeps store only trajectory_csv.
  std::vector<std::string> episode_trajectories_csv;
};

// The message of a finished cell between MPI ranks.
nlohmann::json to_json(const CellResult& result);
CellResult cell_result_from_json(const nlohmann::json& json);

}  // namespace ssmc::experiments
