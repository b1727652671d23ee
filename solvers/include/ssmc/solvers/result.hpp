#pragma once
// The one result type of every offline solver: each returned point with its decision vector, its
// objectives, our own constraint check and the solver's statistics.
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace ssmc::solvers {

// How a solver's run for one point ended, in the same words for every library; the library's own
// status stays beside it as text. NLopt reports both a met tolerance and an exhausted evaluation
// budget as success (result > 0); the outcome tells them apart.
enum class SolveOutcome {
  converged,   // a tolerance or stop value met (Ipopt: Solve_Succeeded)
  acceptable,  // Ipopt: Solved_To_Acceptable_Level
  budget,      // the evaluation, iteration or time budget ran out (swarms: their generations)
  stalled,     // no further progress (NLopt roundoff_limited, Ipopt's search direction too small)
  infeasible,  // the library gave up on feasibility (Ipopt: infeasible, restoration failed)
  failed,      // any other error or stop
};
std::string_view to_string(SolveOutcome outcome) noexcept;

struct PointStats {
  std::string status;    // the library's own exit status, in its words
  int iterations = -1;   // -1: the library does not report iterations (NLopt)
  long evaluations = 0;  // problem evaluations (value or value with gradient)
  double seconds = 0.0;  // wall time of this point (swarm: of the whole run)
  SolveOutcome outcome = SolveOutcome::budget;
};

struct SolvedPoint {
  std::string label;  // e.g. "tau1=0.300" or "eps=171.2" or "archive"
  // The tau_1 or epsilon that produced the point; NaN for anchors and swarm archives.
  double weight = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> decision;
  std::vector<double> objectives;     // minimised, as the problem returns them
  double constraint_violation = 0.0;  // computed by ssmc::problem::constraint_violation
  bool feasible = false;              // constraint_violation <= options.feasibility_tolerance
  PointStats stats;
};

struct SolverResult {
  std::string solver;
  std::string problem;
  std::vector<SolvedPoint> points;  // every point the solver returned, feasible or not
  double seconds = 0.0;             // wall time of the whole run
  long evaluations = 0;             // problem evaluations of the whole run

  // The feasible points that no other feasible point dominates, in ascending first objective.
  std::vector<SolvedPoint> front_points() const;
};

}  // namespace ssmc::solvers
