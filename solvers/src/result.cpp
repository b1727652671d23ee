#include "ssmc/solvers/result.hpp"

#include "ssmc/solvers/detail/dominance.hpp"

namespace ssmc::solvers {

std::string_view to_string(SolveOutcome outcome) noexcept {
  switch (outcome) {
    case SolveOutcome::converged:
      return "converged";
    case SolveOutcome::acceptable:
      return "acceptable";
    case SolveOutcome::budget:
      return "budget";
    case SolveOutcome::stalled:
      return "stalled";
    case SolveOutcome::infeasible:
      return "infeasible";
    case SolveOutcome::failed:
      return "failed";
  }
  return "failed";
}

std::vector<SolvedPoint> SolverResult::front_points() const {
  std::vector<SolvedPoint> feasible;
  for (const auto& p : points)
    if (p.feasible) feasible.push_back(p);
  return detail::non_dominated(std::move(feasible));
}

}  // namespace ssmc::solvers
