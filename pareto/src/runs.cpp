#include "ssmc/pareto/runs.hpp"

#include <cmath>
#include <stdexcept>

#include "ssmc/atomic_file.hpp"

namespace ssmc::pareto {

void Runs::add_columns(const Front& columns) {
  if (!have_columns_) {
    Front names_only;
    names_only.objective_names = columns.objective_names;
    names_only.directions = columns.directions;
    names_only.validate();
    if (names_only.objective_count() == 0) throw std::invalid_argument("Front has no objectives");
    objective_names_ = columns.objective_names;
    directions_ = columns.directions;
    row_.resize(objective_names_.size());
    have_columns_ = true;
    return;
  }
  if (columns.objective_names != objective_names_ || columns.directions != directions_) {
    throw std::invalid_argument(
        "fronts to merge have different objective columns or directions; compare only fronts of "
        "the same objectives");
  }
}

void Runs::add(const FrontPoint& point) {
  if (!have_columns_) throw std::invalid_argument("Runs::add: a point before the columns");
  if (point.objectives.size() != objective_names_.size()) {
    throw std::invalid_argument("Front point of solver '" + point.solver + "' has " +
                                std::to_string(point.objectives.size()) +
                                " objectives; the front has " +
                                std::to_string(objective_names_.size()));
  }
  const bool same_as_last = last_ < runs_.size() && runs_[last_].seed == point.seed &&
                            runs_[last_].solver == point.solver &&
                            runs_[last_].scenario == point.scenario;
  if (!same_as_last) {
    auto [it, inserted] =
        index_.emplace(std::make_tuple(point.solver, point.scenario, point.seed), runs_.size());
    if (inserted) {
      Run run;
      run.scenario = point.scenario;
      run.solver = point.solver;
      run.seed = point.seed;
      run.feasible = PointSet(objective_names_.size());
      runs_.push_back(std::move(run));
    }
    last_ = it->second;
  }
  Run& run = runs_[last_];
  const std::size_t index_in_run = run.rows++;
  ++point_count_;
  if (!point.feasible) return;
  for (std::size_t j = 0; j < row_.size(); ++j) {
    const double v = point.objectives[j];
    if (!std::isfinite(v)) {
      throw std::invalid_argument("feasible point " + std::to_string(index_in_run) + " (solver '" +
                                  point.solver + "', seed " + std::to_string(point.seed) +
                                  ") has " + objective_names_[j] + " = " + std::to_string(v) +
                                  "; objectives must be finite");
    }
    row_[j] = directions_[j] == Direction::maximise ? -v : v;
  }
  run.feasible.push_back(row_);
}

void Runs::add(const Front& front) {
  front.validate();
  add_columns(front);
  for (const FrontPoint& point : front.points) add(point);
}

Runs read_runs(std::span<const std::filesystem::path> files) {
  Runs runs;
  for (const auto& file : files) {
    const std::string text = read_file(file);
    visit_front_csv(
        text, file.string(), [&](const Front& columns) { runs.add_columns(columns); },
        [&](const FrontPoint& point) { runs.add(point); });
  }
  return runs;
}

}  // namespace ssmc::pareto
