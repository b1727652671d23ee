// MOPSO of Coello Coello, Toscano Pulido, Salazar Lechuga, "Handling multiple objectives with
// particle swarm optimization", IEEE TEC 8(3), 2004. Section numbers below refer to that paper.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "ssmc/random.hpp"
#include "ssmc/solvers/detail/swarm_member.hpp"
#include "ssmc/solvers/swarm.hpp"

namespace ssmc::solvers {

namespace {

using detail::Member;

// The adaptive grid of Sec. III-B over the archive's objective values, `divisions` per objective:
// each member's hypercube.
std::vector<long> hypercubes(const std::vector<Member>& archive, std::size_t divisions) {
  const long cells = static_cast<long>(divisions);
  const std::size_t m = archive.front().f.size();
  std::vector<double> low(m, std::numeric_limits<double>::infinity());
  std::vector<double> high(m, -std::numeric_limits<double>::infinity());
  for (const auto& a : archive)
    for (std::size_t k = 0; k < m; ++k) {
      low[k] = std::min(low[k], a.f[k]);
      high[k] = std::max(high[k], a.f[k]);
    }
  std::vector<long> cube(archive.size(), 0);
  for (std::size_t i = 0; i < archive.size(); ++i) {
    long index = 0;
    for (std::size_t k = 0; k < m; ++k) {
      const double width = high[k] - low[k];
      long cell = width > 0.0 ? static_cast<long>((archive[i].f[k] - low[k]) / width *
                                                  static_cast<double>(divisions))
                              : 0;
      cell = std::clamp(cell, 0L, cells - 1);
      index = index * cells + cell;
    }
    cube[i] = index;
  }
  return cube;
}

std::map<long, std::vector<std::size_t>> members_by_cube(const std::vector<long>& cube) {
  std::map<long, std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < cube.size(); ++i) members[cube[i]].push_back(i);
  return members;
}

// Sec. III-B (3): roulette over the occupied hypercubes with fitness x / count, then a uniformly
// chosen member of the chosen hypercube.
std::size_t select_leader(const std::map<long, std::vector<std::size_t>>& members,
                          double cube_fitness, Rng& rng) {
  double total = 0.0;
  for (const auto& [cube, list] : members) total += cube_fitness / static_cast<double>(list.size());
  double ticket = rng.uniform() * total;
  for (const auto& [cube, list] : members) {
    ticket -= cube_fitness / static_cast<double>(list.size());
    if (ticket <= 0.0) return list[rng.below(list.size())];
  }
  const auto& last = members.rbegin()->second;
  return last[rng.below(last.size())];
}

// Sec. III-B (6c): a full archive drops a member of its most crowded hypercube.
void trim_archive(std::vector<Member>& archive, std::size_t size, std::size_t divisions, Rng& rng) {
  while (archive.size() > size) {
    const auto members = members_by_cube(hypercubes(archive, divisions));
    const std::vector<std::size_t>* crowded = nullptr;
    for (const auto& [cube, list] : members)
      if (crowded == nullptr || list.size() > crowded->size()) crowded = &list;
    archive.erase(archive.begin() +
                  static_cast<std::ptrdiff_t>((*crowded)[rng.below(crowded->size())]));
  }
}

}  // namespace

SolverResult solve_with_mopso(const problem::Problem& problem, const SolverOptions& options) {
  options.validate();
  const MopsoParameters& p = options.mopso;
  const auto start = std::chrono::steady_clock::now();
  Rng rng(options.seed, "mopso");
  detail::CountingEvaluator evaluator(problem, options.feasibility_tolerance);
  const auto& bounds = problem.bounds();
  const std::size_t n = problem.dimension();

  std::vector<Member> particles;
  for (auto& x : detail::initial_positions(problem, options, rng))
    particles.push_back(evaluator.evaluate(std::move(x)));
  std::vector<Member> personal_best = particles;
  std::vector<std::vector<double>> velocity(particles.size(), std::vector<double>(n, 0.0));
  std::vector<Member> archive;
  for (const auto& p : particles) detail::offer_to_archive(archive, p, evaluator);
  trim_archive(archive, options.archive_size, p.divisions, rng);

  const std::size_t iterations = (options.budget_evaluations - particles.size()) / particles.size();
  for (std::size_t t = 0; t < iterations; ++t) {
    const auto members = members_by_cube(hypercubes(archive, p.divisions));
    // Sec. IV-E: the mutation reaches every particle at first and its probability and range
    // shrink with the iterations, as (1 - t/(T*rate))^(1/rate), to zero after rate*T iterations.
    const double progress =
        static_cast<double>(t) / (static_cast<double>(iterations) * p.mutation_rate);
    const double mutation = progress < 1.0 ? std::pow(1.0 - progress, 1.0 / p.mutation_rate) : 0.0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
      const Member& leader = archive[select_leader(members, p.cube_fitness, rng)];
      std::vector<double> x = particles[i].x;
      for (std::size_t j = 0; j < n; ++j) {
        // Sec. III-B (4a): VEL = W*VEL + R1*(PBEST - POP) + R2*(REP[h] - POP).
        velocity[i][j] = p.inertia * velocity[i][j] +
                         rng.uniform() * (personal_best[i].x[j] - x[j]) +
                         rng.uniform() * (leader.x[j] - x[j]);
        x[j] += velocity[i][j];
        // Sec. III-B (4c): a particle leaving the box takes the bound and reverses its velocity.
        if (x[j] < bounds.lower[j]) {
          x[j] = bounds.lower[j];
          velocity[i][j] = -velocity[i][j];
        } else if (x[j] > bounds.upper[j]) {
          x[j] = bounds.upper[j];
          velocity[i][j] = -velocity[i][j];
        }
      }
      if (rng.uniform() < mutation) {
        const std::size_t j = rng.below(n);
        const double range = (bounds.upper[j] - bounds.lower[j]) * mutation;
        const double low = std::max(bounds.lower[j], x[j] - range);
        const double high = std::min(bounds.upper[j], x[j] + range);
        x[j] = rng.uniform(low, high);
      }
      particles[i] = evaluator.evaluate(std::move(x));
      // Sec. III-B (6d): the personal best is replaced when dominated, kept when dominating,
      // and otherwise one of the two is kept at random.
      if (evaluator.beats(particles[i], personal_best[i]) ||
          (!evaluator.beats(personal_best[i], particles[i]) && rng.uniform() < 0.5))
        personal_best[i] = particles[i];
    }
    for (const auto& p : particles) detail::offer_to_archive(archive, p, evaluator);
    trim_archive(archive, options.archive_size, p.divisions, rng);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return detail::archive_result("mopso", problem, archive, options, evaluator.evaluations(),
                                static_cast<int>(iterations), seconds);
}

}  // namespace ssmc::solvers
