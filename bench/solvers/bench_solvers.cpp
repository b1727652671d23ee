// Wall time of an 11-point front of every registered solver on the SSMCMOP of the default
// scenario (seed 6, the realisation the tests use), and SSMCMOP evaluations per second.
// Settings: gradient sweeps 11 points, at most 300 iterations (Ipopt) / evaluations (NLopt) per
// point; swarms 20 000 evaluations, population 100, archive 100 (their front is the archive).
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "ssmc/pareto/hypervolume.hpp"
#include "ssmc/pareto/point_set.hpp"
#include "ssmc/solvers/registry.hpp"
#include "ssmc/solvers/ssmcmop_setup.hpp"
#include "ssmc/uav_energy.hpp"

namespace {

const ssmc::solvers::SsmcmopSetup& setup() {
  static const ssmc::solvers::SsmcmopSetup s = [] {
    ssmc::solvers::SolverOptions options;
    options.points = 11;
    options.max_evaluations_per_point = 300;
    options.budget_evaluations = 20000;
    options.population = 100;
    return ssmc::solvers::make_ssmcmop_setup(ssmc::default_scenario(), 6, options);
  }();
  return s;
}

void BM_ssmcmop_evaluate(benchmark::State& state) {
  const auto& s = setup();
  const std::vector<double> x = s.options.warm_start;
  for (auto _ : state) benchmark::DoNotOptimize(s.problem.evaluate(x));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ssmcmop_evaluate);

void BM_ssmcmop_evaluate_with_gradient(benchmark::State& state) {
  const auto& s = setup();
  const std::vector<double> x = s.options.warm_start;
  for (auto _ : state) benchmark::DoNotOptimize(s.problem.evaluate_with_gradient(x));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ssmcmop_evaluate_with_gradient);

void BM_front_11_points(benchmark::State& state, const std::string& solver) {
  const auto& s = setup();
  const ssmc::problem::Problem problem = s.problem;
  for (auto _ : state) {
    const auto result = ssmc::solvers::solve(solver, problem, s.options);
    state.counters["front_points"] = static_cast<double>(result.front_points().size());
    state.counters["evaluations"] = static_cast<double>(result.evaluations);
  }
}

// The SSMCMOP with its Jacobian pattern hidden: what Ipopt factorised before the problem declared
// its slot structure (every one of the 160 x 161 entries), for a before/after in one run.
struct DenseSsmcmop {
  ssmc::problem::Ssmcmop inner;
  std::string name() const { return "ssmcmop-dense"; }
  std::size_t dimension() const { return inner.dimension(); }
  std::size_t objective_count() const { return 2; }
  std::size_t inequality_count() const { return inner.inequality_count(); }
  ssmc::problem::Bounds bounds() const { return inner.bounds(); }
  ssmc::problem::Evaluation evaluate(std::span<const double> x) const { return inner.evaluate(x); }
  ssmc::problem::EvaluationWithGradient evaluate_with_gradient(std::span<const double> x) const {
    return inner.evaluate_with_gradient(x);
  }
};

// `ssmc solve --solver ipopt|eps-ipopt --points 11` on the clairvoyant SSMCMOP of one seed, with
// the default options (max_iter 3000 per point): CPU time, evaluations, feasible front points and
// their hypervolume against (f1 = 0, f2 = 1.1 x hover energy), the report's reference.
void BM_ipopt_front(benchmark::State& state, const std::string& solver, bool sparse) {
  const auto seed = static_cast<std::uint64_t>(state.range(0));
  static std::map<std::uint64_t, ssmc::solvers::SsmcmopSetup> setups;
  if (!setups.count(seed)) {
    ssmc::solvers::SolverOptions options;
    options.points = 11;
    setups.emplace(seed,
                   ssmc::solvers::make_ssmcmop_setup(ssmc::default_scenario(), seed, options));
  }
  const auto& s = setups.at(seed);
  const ssmc::problem::Problem problem =
      sparse ? ssmc::problem::Problem(s.problem) : ssmc::problem::Problem(DenseSsmcmop{s.problem});
  const ssmc::Scenario& scenario = s.problem.scenario();
  const double reference[2] = {
      0.0, 1.1 * ssmc::propulsion_power_w(scenario.propulsion, 0.0) * scenario.time.slot_s};
  for (auto _ : state) {
    const auto result = ssmc::solvers::solve(solver, problem, s.options);
    ssmc::pareto::PointSet feasible(2);
    for (const auto& p : result.front_points())
      if (p.feasible) feasible.push_back(p.objectives);
    state.counters["front_points"] = static_cast<double>(feasible.size());
    state.counters["evaluations"] = static_cast<double>(result.evaluations);
    state.counters["hypervolume"] = ssmc::pareto::hypervolume(feasible, reference);
  }
}

const bool registered = [] {
  for (const char* solver : {"ipopt", "eps-ipopt"})
    for (const bool sparse : {false, true})
      benchmark::RegisterBenchmark(
          (std::string("BM_ipopt_front/") + solver + (sparse ? "/sparse" : "/dense")).c_str(),
          BM_ipopt_front, std::string(solver), sparse)
          ->ArgName("seed")
          ->Arg(6)
          ->Arg(1)
          ->Arg(2)
          ->Arg(3)
          ->Iterations(1)
          ->Unit(benchmark::kSecond);
  for (const auto& name : ssmc::solvers::solver_names())
    benchmark::RegisterBenchmark(("BM_front_11_points/" + name).c_str(), BM_front_11_points, name)
        ->Iterations(1)
        ->Unit(benchmark::kSecond)
        ->UseRealTime();
  return true;
}();

}  // namespace
