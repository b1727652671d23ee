#include "ssmc/pareto/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "ssmc/atomic_file.hpp"
#include "ssmc/pareto/attainment.hpp"
#include "ssmc/pareto/detail/csv.hpp"
#include "ssmc/pareto/dominance.hpp"
#include "ssmc/pareto/front_points.hpp"
#include "ssmc/pareto/indicators.hpp"
#include "ssmc/pareto/runs.hpp"

namespace ssmc::pareto {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

// A run reduced to what the indicators need; its front is kept apart, in the scenario's list of
// fronts, so the fronts exist once.
struct ScoredRun {
  std::string solver;
  std::uint64_t seed = 0;
  std::size_t feasible = 0;
};

struct ScenarioRuns {
  std::vector<ScoredRun> runs;
  std::vector<PointSet> fronts;  // minimised, feasible, non-dominated; one per run
};

std::vector<double> column(std::span<const RunIndicators> runs, double RunIndicators::*member) {
  std::vector<double> values;
  values.reserve(runs.size());
  for (const auto& run : runs) values.push_back(run.*member);
  return values;
}

std::string number(double value, int digits = 4) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

std::string p_text(const SolverSummary& s) {
  if (s.best) return "best";
  if (s.p_value < 1e-4) return "<1e-4";
  return number(s.p_value, 3);
}

nlohmann::json json_number(double value) {
  if (std::isfinite(value)) return value;
  return nullptr;  // JSON has no NaN or infinity; the CSV files keep "nan"/"inf"
}

nlohmann::json json_summary(const Summary& s) {
  return {
      {"count", s.count},          {"median", json_number(s.median)}, {"q1", json_number(s.q1)},
      {"q3", json_number(s.q3)},   {"iqr", json_number(s.iqr)},       {"mean", json_number(s.mean)},
      {"std", json_number(s.std)}, {"min", json_number(s.min)},       {"max", json_number(s.max)}};
}

nlohmann::json json_vector(std::span<const double> values) {
  nlohmann::json out = nlohmann::json::array();
  for (double v : values) out.push_back(json_number(v));
  return out;
}

}  // namespace

Comparison compare(std::span<const Front> fronts, const CompareOptions& options) {
  Runs runs;
  for (const Front& front : fronts) runs.add(front);
  return compare(std::move(runs), options);
}

namespace {

// Stage 1: the runs grouped by scenario, in the order the scenarios first appear; each run keeps
// only its non-dominated feasible points from here on.
std::vector<std::pair<std::string, ScenarioRuns>> group_by_scenario(Runs& input) {
  std::vector<std::pair<std::string, ScenarioRuns>> groups;
  std::map<std::string, std::size_t> at;
  for (Run& run : input.runs()) {
    const auto [it, added] = at.try_emplace(run.scenario, groups.size());
    if (added) groups.emplace_back(run.scenario, ScenarioRuns{});
    ScenarioRuns& scenario = groups[it->second].second;
    scenario.runs.push_back({run.solver, run.seed, run.feasible.size()});
    scenario.fronts.push_back(non_dominated(run.feasible));
    run.feasible = PointSet(run.feasible.dimension());
  }
  return groups;
}

// Stage 2: the scenario's normalisation, hypervolume frame and reference front (the normalised
// non-dominated union of its runs' fronts).
ScenarioFrame scenario_frame(const std::string& scenario, const std::vector<PointSet>& sets,
                             const CompareOptions& options, std::span<const Direction> directions) {
  const std::size_t m = directions.size();
  PointSet union_points(m);
  std::size_t union_size = 0;
  for (const PointSet& set : sets) union_size += set.size();
  union_points.reserve(union_size);
  for (const PointSet& set : sets) {
    for (std::size_t i = 0; i < set.size(); ++i) union_points.push_back(set[i]);
  }
  ScenarioFrame sf;
  sf.scenario = scenario;
  sf.has_feasible_points = !union_points.empty();
  try {
    if (sf.has_feasible_points) {
      sf.normalisation = Normalisation::of_union(sets);
      sf.frame = make_frame(options.reference, sets, directions);
    } else {
      // Nothing feasible to normalise by: every run scores HV 0 and infinite distances, and the
      // scenario is flagged rather than aborting the other scenarios' comparison.
      sf.normalisation.ideal.assign(m, not_a_number);
      sf.normalisation.nadir.assign(m, not_a_number);
      sf.frame.reference = options.reference.is_user()
                               ? to_minimisation(*options.reference.user_point(), directions)
                               : std::vector<double>(m, 1.0 + options.reference.offset());
    }
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("scenario '" + scenario + "': " + e.what());
  }
  if (sf.frame.reference.size() != m) {
    throw std::invalid_argument("reference point has " + std::to_string(sf.frame.reference.size()) +
                                " coordinates; the fronts have " + std::to_string(m) +
                                " objectives");
  }
  sf.reference_front =
      sf.has_feasible_points ? sf.normalisation.apply(non_dominated(union_points)) : PointSet(m);
  return sf;
}

// Stage 3: each run's indicators in the scenario's frame (HV) and normalised space (distances).
RunIndicators score_run(const ScenarioFrame& sf, const ScoredRun& run, const PointSet& front) {
  RunIndicators r;
  r.scenario = sf.scenario;
  r.solver = run.solver;
  r.seed = run.seed;
  r.feasible_points = run.feasible;
  r.front_points = front.size();
  r.hypervolume = sf.frame.hypervolume(front);
  if (front.empty()) {
    r.igd = r.igd_plus = r.gd = r.additive_epsilon = infinity;
    r.spacing = not_a_number;
  } else {
    const PointSet normalised = sf.normalisation.apply(front);
    r.igd = inverted_generational_distance(normalised, sf.reference_front);
    r.igd_plus = inverted_generational_distance_plus(normalised, sf.reference_front);
    r.gd = generational_distance(normalised, sf.reference_front);
    r.additive_epsilon = additive_epsilon(normalised, sf.reference_front);
    r.spacing = normalised.size() >= 2 ? spacing(normalised) : not_a_number;
  }
  return r;
}

// Stage 4: per solver, summaries of each indicator, the rank and the tests on the hypervolume.
std::vector<SolverSummary> summarise_solvers(const std::string& scenario,
                                             std::span<const RunIndicators> scenario_runs) {
  std::map<std::string, std::vector<RunIndicators>> by_solver;
  std::vector<IndicatorSample> hv_samples;
  for (const RunIndicators& r : scenario_runs) {
    by_solver[r.solver].push_back(r);
    hv_samples.push_back({r.scenario, r.solver, r.hypervolume});
  }
  std::vector<SolverSummary> summaries;
  for (const GroupStatistics& g : rank_groups(hv_samples, true)) {
    const auto& rs = by_solver[g.solver];
    SolverSummary s;
    s.scenario = scenario;
    s.solver = g.solver;
    s.runs = rs.size();
    s.hypervolume = g.summary;
    s.igd_plus = summarise(column(rs, &RunIndicators::igd_plus));
    s.igd = summarise(column(rs, &RunIndicators::igd));
    s.additive_epsilon = summarise(column(rs, &RunIndicators::additive_epsilon));
    s.rank = g.rank;
    s.best = g.best;
    s.p_value = g.p_value;
    s.a12 = g.a12;
    summaries.push_back(s);
  }
  return summaries;
}

// Stage 5 (two objectives): each solver's 50 % attainment surface, in the order solvers appear.
void add_median_attainment(const ScenarioFrame& sf, const ScenarioRuns& group,
                           std::vector<AttainmentSurface>& out) {
  std::vector<std::string> solver_order;
  for (const ScoredRun& run : group.runs)
    if (std::find(solver_order.begin(), solver_order.end(), run.solver) == solver_order.end())
      solver_order.push_back(run.solver);
  for (const std::string& solver : solver_order) {
    std::vector<PointSet> solver_runs;
    for (std::size_t k = 0; k < group.runs.size(); ++k) {
      if (group.runs[k].solver == solver) solver_runs.push_back(group.fronts[k]);
    }
    const PointSet surface =
        sf.has_feasible_points ? median_attainment_surface_2d(solver_runs) : PointSet(2);
    out.push_back({sf.scenario, solver, surface});
  }
}

}  // namespace

Comparison compare(Runs input, const CompareOptions& options) {
  if (input.point_count() == 0) throw std::invalid_argument("compare: the fronts hold no points");
  Comparison result;
  result.objective_names = input.objective_names();
  result.directions = input.directions();
  result.user_reference = options.reference.is_user();
  for (const auto& [scenario, group] : group_by_scenario(input)) {
    ScenarioFrame sf = scenario_frame(scenario, group.fronts, options, result.directions);
    std::vector<RunIndicators> scenario_runs;
    for (std::size_t k = 0; k < group.runs.size(); ++k)
      scenario_runs.push_back(score_run(sf, group.runs[k], group.fronts[k]));
    const std::vector<SolverSummary> summaries = summarise_solvers(scenario, scenario_runs);
    if (result.objective_names.size() == 2)
      add_median_attainment(sf, group, result.median_attainment);
    result.runs.insert(result.runs.end(), scenario_runs.begin(), scenario_runs.end());
    result.solvers.insert(result.solvers.end(), summaries.begin(), summaries.end());
    result.scenarios.push_back(std::move(sf));
  }
  return result;
}

std::string format_comparison_text(const Comparison& c) {
  std::vector<std::vector<std::string>> rows;
  rows.push_back({"scenario", "solver", "runs", "HV median [IQR]", "IGD+ median [IQR]", "rank",
                  "p-value", "A12"});
  for (const SolverSummary& s : c.solvers) {
    rows.push_back({s.scenario, s.solver, std::to_string(s.runs),
                    number(s.hypervolume.median) + " [" + number(s.hypervolume.iqr) + "]",
                    number(s.igd_plus.median) + " [" + number(s.igd_plus.iqr) + "]",
                    std::to_string(s.rank), p_text(s), number(s.a12, 3)});
  }
  std::vector<std::size_t> width(rows.front().size(), 0);
  for (const auto& row : rows) {
    for (std::size_t j = 0; j < row.size(); ++j) width[j] = std::max(width[j], row[j].size());
  }
  std::string out;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t j = 0; j < rows[r].size(); ++j) {
      out += rows[r][j];
      if (j + 1 < rows[r].size()) out += std::string(width[j] - rows[r][j].size() + 2, ' ');
    }
    out += '\n';
  }
  for (const ScenarioFrame& sf : c.scenarios) {
    if (!sf.has_feasible_points) {
      out += "note: scenario '" + sf.scenario +
             "' has no feasible point in any run: HV 0 and IGD+ inf for every run\n";
    }
  }
  return out;
}

std::string format_comparison_csv(const Comparison& c) {
  using detail::csv_field;
  using detail::format_double;
  std::string out =
      "scenario,solver,runs,hv_median,hv_q1,hv_q3,hv_iqr,hv_mean,hv_std,igd_plus_median,"
      "igd_plus_iqr,igd_plus_mean,igd_plus_std,igd_median,igd_iqr,epsilon_median,epsilon_iqr,rank,"
      "p_value,a12\n";
  for (const SolverSummary& s : c.solvers) {
    out += csv_field(s.scenario) + ',' + csv_field(s.solver) + ',' + std::to_string(s.runs);
    for (double v : {s.hypervolume.median, s.hypervolume.q1, s.hypervolume.q3, s.hypervolume.iqr,
                     s.hypervolume.mean, s.hypervolume.std, s.igd_plus.median, s.igd_plus.iqr,
                     s.igd_plus.mean, s.igd_plus.std, s.igd.median, s.igd.iqr,
                     s.additive_epsilon.median, s.additive_epsilon.iqr}) {
      out += ',' + format_double(v);
    }
    out += ',' + std::to_string(s.rank) + ',' + (s.best ? "" : format_double(s.p_value)) + ',' +
           format_double(s.a12) + '\n';
  }
  return out;
}

std::string format_comparison_markdown(const Comparison& c) {
  std::string out =
      "| scenario | solver | runs | HV median [IQR] | HV mean ± std | IGD+ median [IQR] | rank | "
      "p-value | A12 |\n|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
  auto escape = [](const std::string& s) {
    std::string e;
    for (char ch : s) {
      if (ch == '|') e += '\\';
      e += ch;
    }
    return e;
  };
  for (const SolverSummary& s : c.solvers) {
    out += "| " + escape(s.scenario) + " | " + escape(s.solver) + " | " + std::to_string(s.runs) +
           " | " + number(s.hypervolume.median) + " [" + number(s.hypervolume.iqr) + "] | " +
           number(s.hypervolume.mean) + " ± " + number(s.hypervolume.std) + " | " +
           number(s.igd_plus.median) + " [" + number(s.igd_plus.iqr) + "] | " +
           std::to_string(s.rank) + " | " + p_text(s) + " | " + number(s.a12, 3) + " |\n";
  }
  out += "\nHV: ";
  out += c.user_reference
             ? "user reference point, natural units (maximised objectives negated)."
             : "normalised by the ideal and nadir of each scenario's union of fronts, reference "
               "(1 + offset) in every objective.";
  out +=
      " IGD+ against the normalised non-dominated union. p-value: two-sided Mann-Whitney U of HV "
      "against the best solver; A12: P(HV of this solver > HV of the best).\n";
  for (const ScenarioFrame& sf : c.scenarios) {
    if (!sf.has_feasible_points) {
      out += "\nScenario " + sf.scenario +
             ": no feasible point in any run (HV 0 and IGD+ inf for every run).\n";
    }
  }
  return out;
}

std::string format_comparison_json(const Comparison& c) {
  nlohmann::json j;
  j["objectives"] = c.objective_names;
  std::vector<std::string> dirs;
  for (Direction d : c.directions) dirs.emplace_back(to_string(d));
  j["directions"] = dirs;
  j["reference_policy"] = c.user_reference ? "user" : "union_nadir";
  j["scenarios"] = nlohmann::json::array();
  for (const ScenarioFrame& sf : c.scenarios) {
    j["scenarios"].push_back(
        {{"scenario", sf.scenario},
         {"reference_minimised", json_vector(sf.frame.reference)},
         {"normalised", sf.frame.normalisation.has_value()},
         {"ideal_natural", json_vector(from_minimisation(sf.normalisation.ideal, c.directions))},
         {"nadir_natural", json_vector(from_minimisation(sf.normalisation.nadir, c.directions))},
         {"reference_front_points", sf.reference_front.size()},
         {"has_feasible_points", sf.has_feasible_points}});
  }
  j["solvers"] = nlohmann::json::array();
  for (const SolverSummary& s : c.solvers) {
    j["solvers"].push_back({{"scenario", s.scenario},
                            {"solver", s.solver},
                            {"runs", s.runs},
                            {"hypervolume", json_summary(s.hypervolume)},
                            {"igd_plus", json_summary(s.igd_plus)},
                            {"igd", json_summary(s.igd)},
                            {"additive_epsilon", json_summary(s.additive_epsilon)},
                            {"rank", s.rank},
                            {"best", s.best},
                            {"p_value", json_number(s.p_value)},
                            {"a12", json_number(s.a12)}});
  }
  j["runs"] = nlohmann::json::array();
  for (const RunIndicators& r : c.runs) {
    j["runs"].push_back({{"scenario", r.scenario},
                         {"solver", r.solver},
                         {"seed", r.seed},
                         {"feasible_points", r.feasible_points},
                         {"front_points", r.front_points},
                         {"hypervolume", json_number(r.hypervolume)},
                         {"igd", json_number(r.igd)},
                         {"igd_plus", json_number(r.igd_plus)},
                         {"gd", json_number(r.gd)},
                         {"additive_epsilon", json_number(r.additive_epsilon)},
                         {"spacing", json_number(r.spacing)}});
  }
  return j.dump(2) + "\n";
}

std::string format_runs_csv(const Comparison& c) {
  using detail::csv_field;
  using detail::format_double;
  std::string out =
      "scenario,solver,seed,feasible_points,front_points,hypervolume,igd,igd_plus,gd,"
      "additive_epsilon,spacing\n";
  for (const RunIndicators& r : c.runs) {
    out += csv_field(r.scenario) + ',' + csv_field(r.solver) + ',' + std::to_string(r.seed) + ',' +
           std::to_string(r.feasible_points) + ',' + std::to_string(r.front_points);
    for (double v : {r.hypervolume, r.igd, r.igd_plus, r.gd, r.additive_epsilon, r.spacing}) {
      out += ',' + format_double(v);
    }
    out += '\n';
  }
  return out;
}

void write_comparison(const Comparison& c, const std::filesystem::path& directory) {
  std::filesystem::create_directories(directory);
  write_file_atomically(directory / "table.csv", format_comparison_csv(c));
  write_file_atomically(directory / "table.json", format_comparison_json(c));
  write_file_atomically(directory / "table.md", format_comparison_markdown(c));
  write_file_atomically(directory / "runs.csv", format_runs_csv(c));
  if (!c.median_attainment.empty()) {
    Front columns;
    columns.objective_names = c.objective_names;
    columns.directions = c.directions;
    std::size_t surface = 0, corner = 0;
    const std::string text = format_front_csv(columns, [&](FrontPoint& point) {
      while (surface < c.median_attainment.size() &&
             corner == c.median_attainment[surface].minimised.size()) {
        ++surface;
        corner = 0;
      }
      if (surface == c.median_attainment.size()) return false;
      const AttainmentSurface& s = c.median_attainment[surface];
      point = FrontPoint{};
      point.solver = s.solver;
      point.scenario = s.scenario;
      point.objectives = from_minimisation(s.minimised[corner++], c.directions);
      return true;
    });
    write_file_atomically(directory / "attainment_50.csv", text);
  }
}

}  // namespace ssmc::pareto
