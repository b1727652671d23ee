#include "ssmc/solvers/options.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ssmc::solvers {

HessianChoice parse_hessian_choice(std::string_view text) {
  if (text == "exact") return HessianChoice::exact;
  if (text == "limited-memory") return HessianChoice::limited_memory;
  throw std::invalid_argument("hessian '" + std::string(text) +
                              "' is unknown; the choices are exact, limited-memory");
}

std::string_view hessian_choice_name(HessianChoice choice) {
  return choice == HessianChoice::exact ? "exact" : "limited-memory";
}

void SolverOptions::validate() const {
  std::string errors;
  auto rule = [&](bool ok, const std::string& text) {
    if (!ok) errors += (errors.empty() ? "" : "; ") + text;
  };
  rule(points >= 2, "points = " + std::to_string(points) + " must be >= 2");
  rule(population >= 4, "population = " + std::to_string(population) + " must be >= 4");
  rule(budget_evaluations >= population,
       "budget_evaluations = " + std::to_string(budget_evaluations) +
           " must be >= population = " + std::to_string(population));
  rule(archive_size >= 2, "archive_size = " + std::to_string(archive_size) + " must be >= 2");
  rule(std::isfinite(feasibility_tolerance) && feasibility_tolerance >= 0.0,
       "feasibility_tolerance = " + std::to_string(feasibility_tolerance) +
           " must be finite and >= 0");
  rule(
      max_evaluations_per_point >= 1,
      "max_evaluations_per_point = " + std::to_string(max_evaluations_per_point) + " must be >= 1");
  rule(std::isfinite(relative_tolerance) && relative_tolerance > 0.0,
       "relative_tolerance = " + std::to_string(relative_tolerance) + " must be finite and > 0");
  rule(std::isfinite(penalty_weight) && penalty_weight > 0.0,
       "penalty_weight = " + std::to_string(penalty_weight) + " must be finite and > 0");
  for (double s : objective_scales)
    rule(std::isfinite(s) && s > 0.0,
         "objective_scales entry " + std::to_string(s) + " must be finite and > 0");
  if (!errors.empty()) throw std::invalid_argument("solver options: " + errors);
}

}  // namespace ssmc::solvers
