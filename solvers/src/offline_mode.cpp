#include "ssmc/solvers/offline_mode.hpp"

#include <fmt/format.h>

#include <charconv>
#include <stdexcept>

#include "ssmc/forecast.hpp"
#include "ssmc/played_point.hpp"
#include "ssmc/policies.hpp"
#include "ssmc/replay.hpp"

namespace ssmc::solvers {

namespace {

std::string shortest(double value) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : std::string("nan");
}

std::string join(const std::vector<double>& values) {
  std::string text;
  for (double v : values) {
    if (!text.empty()) text += ' ';
    text += shortest(v);
  }
  return text;
}

}  // namespace

std::string_view to_string(OfflineMode mode) noexcept {
  return mode == OfflineMode::clairvoyant ? "clairvoyant" : "planned";
}

OfflineMode parse_offline_mode(std::string_view text) {
  if (text == "clairvoyant") return OfflineMode::clairvoyant;
  if (text == "planned") return OfflineMode::planned;
  throw std::invalid_argument(
      fmt::format("mode '{}' is unknown; the offline modes are clairvoyant, planned", text));
}

double planned_backoff_db(const Scenario& scenario) {
  const double receivers = static_cast<double>(scenario.alices.size() + scenario.eves.size());
  const double alpha = scenario.radio.chance_violation_share;
  // α = 0 would ask for no violation at all under an unbounded fading: keep a tiny level.
  return chance_backoff_db(scenario.u2v, std::max(alpha, 1e-6) / receivers);
}

problem::Ssmcmop offline_problem(const Scenario& scenario, std::uint64_t seed, OfflineMode mode) {
  const RealisationFactory factory(scenario);
  if (mode == OfflineMode::clairvoyant)
    return problem::Ssmcmop(scenario, factory.make(seed), kSolverInterferenceMarginDb);
  return problem::Ssmcmop(scenario, forecast_realisation(factory, seed),
                          kSolverInterferenceMarginDb + planned_backoff_db(scenario));
}

PlayedSolution play_solution(const Scenario& scenario, const std::string& key, std::uint64_t seed,
                             const SolvedPoint& point, const std::string& solver,
                             OfflineMode mode) {
  PlayedSolution out;
  out.episode = replay_decision(scenario, seed, point.decision, solver);
  const EpisodeResult* one = &out.episode;
  out.row =
      played_front_point<pareto::FrontPoint>({one, 1}, scenario, key, solver, seed, point.weight);
  out.row.extras.insert(out.row.extras.end(),
                        {{"mode", std::string(to_string(mode))},
                         {"label", point.label},
                         {"status", point.stats.status},
                         {"outcome", std::string(to_string(point.stats.outcome))},
                         {"iterations", std::to_string(point.stats.iterations)},
                         {"evaluations", std::to_string(point.stats.evaluations)},
                         {"seconds", shortest(point.stats.seconds)},
                         {"violation", shortest(point.constraint_violation)},
                         {"decision", join(point.decision)}});
  return out;
}

pareto::Front offline_front(const SolverResult& result, const Scenario& scenario,
                            std::uint64_t seed, OfflineMode mode,
                            std::vector<EpisodeResult>* episodes) {
  pareto::Front front = pareto::make_ssmc_front();
  const std::string key = scenario_key(scenario);  // once: it renders the whole scenario
  for (const auto& p : result.points) {
    PlayedSolution played = play_solution(scenario, key, seed, p, result.solver, mode);
    front.points.push_back(std::move(played.row));
    if (episodes) episodes->push_back(std::move(played.episode));
  }
  return front;
}

}  // namespace ssmc::solvers
