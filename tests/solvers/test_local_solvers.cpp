// NLopt and Ipopt adapters on problems with known optima, and exception propagation.
#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>

#include "literature_problems.hpp"
#include "ssmc/solvers/ipopt_solver.hpp"
#include "ssmc/solvers/nlopt_solver.hpp"
#include "ssmc/solvers/registry.hpp"

using namespace ssmc;
using namespace ssmc::solvers;

namespace {
ScalarisedProblem single(problem::Problem p) {
  return ScalarisedProblem(std::move(p), {1.0}, {1.0});
}
const std::vector<double> kTutorialStart{1.234, 5.678};     // the tutorial's own start point
const std::vector<double> kHs071Start{1.0, 5.0, 5.0, 1.0};  // Hock & Schittkowski's start point

// The message of the exception of type E that f throws, or a note that it threw none.
template <class E, class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "<no exception of the expected type>";
}
}  // namespace

TEST_CASE("NLopt SLSQP, MMA and COBYLA solve the NLopt tutorial", "[solvers][nlopt]") {
  const auto algorithm =
      GENERATE(NloptAlgorithm::slsqp, NloptAlgorithm::mma, NloptAlgorithm::cobyla);
  const ScalarisedProblem p = single(testing::NloptTutorial{});
  LocalSolverSettings settings;
  settings.relative_tolerance = 1e-10;
  const LocalSolution s = solve_with_nlopt(p, algorithm, kTutorialStart, settings);
  INFO(to_string(algorithm) << " status " << s.status << " evaluations " << s.evaluations);
  CHECK(s.converged);
  CHECK(s.objective == Approx(std::sqrt(8.0 / 27.0)).epsilon(1e-5));
  CHECK(s.x[0] == Approx(1.0 / 3.0).epsilon(1e-4));
  CHECK(p.problem().constraint_violation(s.x) < 1e-6);
  CHECK(s.evaluations > 0);
}

TEST_CASE("Ipopt solves the NLopt tutorial and HS071", "[solvers][ipopt]") {
  const LocalSolution tutorial =
      solve_with_ipopt(single(testing::NloptTutorial{}), kTutorialStart, {});
  CHECK(tutorial.converged);
  CHECK(tutorial.objective == Approx(std::sqrt(8.0 / 27.0)).epsilon(1e-6));

  const ScalarisedProblem hs071 = single(testing::Hs071{});
  const LocalSolution s = solve_with_ipopt(hs071, kHs071Start, {});
  INFO("status " << s.status << " iterations " << s.iterations);
  CHECK(s.converged);
  CHECK(s.objective == Approx(17.0140173).epsilon(1e-7));
  CHECK(s.x[1] == Approx(4.7429994).epsilon(1e-5));
  CHECK(hs071.problem().constraint_violation(s.x) < 1e-6);
  CHECK(s.iterations > 0);
  CHECK(s.evaluations >= s.iterations);
}

TEST_CASE(
    "Ipopt with HS071's exact Hessian: the same optimum, and a warm start from its own "
    "primal-dual solution stays there",
    "[solvers][ipopt]") {
  const testing::Hs071WithHessian hs071;
  const ScalarisedProblem exact = single(hs071);
  REQUIRE(exact.has_hessian());
  LocalSolverSettings quasi_newton;
  quasi_newton.hessian = HessianChoice::limited_memory;
  const LocalSolution lbfgs = solve_with_ipopt(exact, kHs071Start, quasi_newton);
  CHECK(*hs071.hessian_calls == 0);
  const LocalSolution newton = solve_with_ipopt(exact, kHs071Start, {});
  INFO("exact: " << newton.status << " " << newton.iterations
                 << " iterations; L-BFGS: " << lbfgs.status << " " << lbfgs.iterations);
  CHECK(*hs071.hessian_calls >= newton.iterations);  // one Newton step per iteration at least
  CHECK(newton.converged);
  CHECK(newton.objective == Approx(17.0140173).epsilon(1e-7));
  CHECK(newton.x[1] == Approx(4.7429994).epsilon(1e-5));
  CHECK(lbfgs.objective == Approx(newton.objective).epsilon(1e-7));
  REQUIRE(newton.multipliers.constraints.size() == 3);
  REQUIRE(newton.multipliers.lower.size() == 4);

  LocalSolverSettings warm;
  warm.dual_start = newton.multipliers;
  const LocalSolution again = solve_with_ipopt(exact, newton.x, warm);
  INFO("warm: " << again.status << " " << again.iterations << " iterations");
  CHECK(again.converged);
  CHECK(again.objective == Approx(17.0140173).epsilon(1e-7));
  CHECK(again.iterations < newton.iterations);
  // Multipliers of the wrong size are not used (a primal start), not an error.
  warm.dual_start.constraints.pop_back();
  CHECK(solve_with_ipopt(exact, newton.x, warm).converged);
}

TEST_CASE("hessian choice: its names, and an unknown one refused by name", "[solvers]") {
  CHECK(parse_hessian_choice("exact") == HessianChoice::exact);
  CHECK(parse_hessian_choice("limited-memory") == HessianChoice::limited_memory);
  CHECK(hessian_choice_name(HessianChoice::limited_memory) == "limited-memory");
  CHECK_THROWS_WITH(parse_hessian_choice("bfgs"),
                    "hessian 'bfgs' is unknown; the choices are exact, limited-memory");
}

TEST_CASE("NLopt SLSQP solves HS071", "[solvers][nlopt]") {
  const ScalarisedProblem hs071 = single(testing::Hs071{});
  const LocalSolution s = solve_with_nlopt(hs071, NloptAlgorithm::slsqp, kHs071Start, {});
  INFO("status " << s.status);
  CHECK(s.objective == Approx(17.0140173).epsilon(1e-6));
  CHECK(hs071.problem().constraint_violation(s.x) < 1e-6);
}

TEST_CASE("an exception thrown inside a callback comes back with its own message",
          "[solvers][nlopt][ipopt]") {
  const ScalarisedProblem p = single(testing::ThrowsBeyond{});
  const std::vector<double> x0{0.1, 0.1};
  for (auto algorithm : {NloptAlgorithm::slsqp, NloptAlgorithm::mma, NloptAlgorithm::cobyla})
    CHECK_THAT(message_of<std::domain_error>([&] { solve_with_nlopt(p, algorithm, x0, {}); }),
               Catch::Matchers::Contains("model left its domain"));
  CHECK_THAT(message_of<std::domain_error>([&] { solve_with_ipopt(p, x0, {}); }),
             Catch::Matchers::Contains("model left its domain"));
  // The sweeps and the registry do not swallow it either.
  SolverOptions options;
  options.warm_start = x0;
  CHECK_THAT(message_of<std::domain_error>(
                 [&] { solve("nlopt-slsqp", testing::ThrowsBeyond{}, options); }),
             Catch::Matchers::Contains("model left its domain"));
}

TEST_CASE("gradient solvers refuse a problem without gradient, naming the way out", "[solvers]") {
  struct NoGradient {
    std::string name() const { return "no_gradient"; }
    std::size_t dimension() const { return 1; }
    std::size_t objective_count() const { return 1; }
    std::size_t inequality_count() const { return 0; }
    problem::Bounds bounds() const { return {{-1.0}, {1.0}}; }
    problem::Evaluation evaluate(std::span<const double> x) const { return {{x[0] * x[0]}, {}}; }
  };
  const ScalarisedProblem p = single(NoGradient{});
  const std::vector<double> x0{0.5};
  CHECK_THAT(message_of<std::invalid_argument>([&] { solve_with_ipopt(p, x0, {}); }),
             Catch::Matchers::Contains("nlopt-cobyla"));
  CHECK_THROWS_AS(solve_with_nlopt(p, NloptAlgorithm::slsqp, x0, {}), std::invalid_argument);
  const LocalSolution s = solve_with_nlopt(p, NloptAlgorithm::cobyla, x0, {});
  CHECK(std::abs(s.x[0]) < 1e-3);
}
