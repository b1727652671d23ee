#include "ssmc/experiments/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <set>
#include <stdexcept>
#include <string_view>

#include "ssmc/atomic_file.hpp"
#include "ssmc/experiments/result_store.hpp"
#include "ssmc/pareto/compare.hpp"
#include "ssmc/pareto/detail/csv.hpp"
#include "ssmc/pareto/hypervolume.hpp"
#include "ssmc/pareto/point_set.hpp"
#include "ssmc/pareto/statistics.hpp"

namespace ssmc::experiments {
namespace {

namespace fs = std::filesystem;

struct Run {
  std::string key, parameters_hash, scenario_hash, solver, kind;
  std::uint64_t seed = 0;
  std::map<std::string, double> metrics;
  pareto::Front front = pareto::make_ssmc_front();
  bool has_front = false;
};

struct Group {
  std::string parameters_hash;
  nlohmann::json parameters;
  std::string label;  // "P_max=20" style, or "default"
};

std::string number(double v) {
  if (std::isnan(v)) return "nan";
  return fmt::format("{:.4g}", v);
}

std::string group_label(const nlohmann::json& parameters) {
  if (parameters.empty()) return "default";
  std::string out;
  for (auto it = parameters.begin(); it != parameters.end(); ++it)
    out += (out.empty() ? "" : ",") + it.key() + "=" +
           (it->is_string() ? it->get<std::string>() : it->dump());
  return out;
}

// A name safe as one path component.
std::string file_name(std::string text) {
  for (char& c : text)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ||
          c == '='))
      c = '_';
  return text;
}

int kind_order(const std::string& kind) {
  static const std::vector<std::string> order{"reference", "policy", "offline", "drl"};
  const auto it = std::find(order.begin(), order.end(), kind);
  return static_cast<int>(it - order.begin());
}

// Atomic write that creates the parent folders first.
void write_file(const fs::path& path, const std::string& content) {
  fs::create_directories(path.parent_path());
  write_file_atomically(path, content);
}

// RFC-4180 quoting, the pareto module's (one copy for every CSV ssmc writes).
using pareto::detail::csv_field;

struct Stats {
  std::size_t n = 0;
  double mean = 0, std = 0, ci = 0, median = 0, q1 = 0, q3 = 0, min = 0, max = 0;
};

Stats stats_of(const std::vector<double>& values) {
  Stats s;
  if (values.empty()) return s;
  const auto summary = pareto::summarise(values);
  s.n = summary.count;
  s.mean = summary.mean;
  s.std = summary.std;
  s.ci = pareto::confidence_half_width_95(summary.std, summary.count);
  s.median = summary.median;
  s.q1 = summary.q1;
  s.q3 = summary.q3;
  s.min = summary.min;
  s.max = summary.max;
  return s;
}

// Median and interquartile range over seeds: inside the physical range of the quantity, unlike a
// mean ± t interval of a skewed or bounded one.
std::string median_iqr(const Stats& s) {
  if (s.n == 0) return "—";
  if (s.n < 2) return number(s.median);
  return number(s.median) + " [" + number(s.q1) + ", " + number(s.q3) + "]";
}

std::string mean_ci(const Stats& s) {
  if (s.n == 0) return "—";
  if (s.n < 2) return number(s.mean);
  return number(s.mean) + " ± " + number(s.ci);
}

class ExperimentReport {
 public:
  ExperimentReport(ResultStore& store, std::string experiment, fs::path dir)
      : store_(store), experiment_(std::move(experiment)), dir_(std::move(dir)) {
    load();
  }

  // Returns the Markdown section of index.md.
  std::string write() {
    fs::create_directories(dir_);
    std::string md = fmt::format("## {}\n\n", experiment_);
    if (const std::string description = store_.experiment_description(experiment_);
        !description.empty())
      md += description + "\n\n";
    if (runs_.empty()) return md + "No finished runs.\n\n";
    const auto hv = hypervolume(md);
    md += summary_table(hv);
    md += constraint_table();
    md += return_table();
    md += latency_table();
    write_file(dir_ / "summary.md", md);
    write_summary_csv();
    export_fronts();
    export_series();
    return md;
  }

 private:
  void load() {
    for (auto& point : store_.grid_points(experiment_)) {
      Group g{std::move(point.parameters_hash), std::move(point.parameters), {}};
      g.label = group_label(g.parameters);
      groups_.push_back(std::move(g));
    }
    std::sort(groups_.begin(), groups_.end(),
              [](const Group& a, const Group& b) { return a.parameters < b.parameters; });
    for (auto& stored : store_.finished_runs(experiment_)) {
      Run r;
      r.key = std::move(stored.key);
      r.parameters_hash = std::move(stored.parameters_hash);
      r.scenario_hash = std::move(stored.scenario_hash);
      r.solver = std::move(stored.solver);
      r.kind = std::move(stored.kind);
      r.seed = stored.seed;
      r.metrics = std::move(stored.metrics);
      r.has_front = !stored.front.empty();
      const std::string label = label_of(r.parameters_hash);
      for (auto& p : stored.front) {
        p.scenario = label;
        r.front.points.push_back(std::move(p));
      }
      runs_.push_back(std::move(r));
    }
    std::sort(runs_.begin(), runs_.end(), [](const Run& a, const Run& b) {
      return std::tuple(kind_order(a.kind), a.solver, a.seed) <
             std::tuple(kind_order(b.kind), b.solver, b.seed);
    });
    for (std::size_t k = 0; k < runs_.size(); ++k) index_[runs_[k].key] = k;
    // Runs whose kind produces fronts but found no point still take part (with an empty front).
    for (auto& r : runs_) r.has_front = r.has_front || r.kind != "reference";
  }

  std::string label_of(const std::string& parameters_hash) const {
    for (const auto& g : groups_)
      if (g.parameters_hash == parameters_hash) return g.label;
    return parameters_hash;
  }

  std::vector<const Run*> runs_of(const Group& g) const {
    std::vector<const Run*> out;
    for (const auto& r : runs_)
      if (r.parameters_hash == g.parameters_hash) out.push_back(&r);
    return out;
  }

  // Solvers of a group in report order, each with its runs.
  std::vector<std::pair<std::string, std::vector<const Run*>>> by_solver(const Group& g) const {
    std::vector<std::pair<std::string, std::vector<const Run*>>> out;
    for (const Run* r : runs_of(g)) {
      if (out.empty() || out.back().first != r->solver) out.push_back({r->solver, {}});
      out.back().second.push_back(r);
    }
    return out;
  }

  static Stats metric(const std::vector<const Run*>& runs, const std::string& name) {
    std::vector<double> values;
    for (const Run* r : runs) {
      const auto it = r->metrics.find(name);
      if (it != r->metrics.end() && !std::isnan(it->second)) values.push_back(it->second);
    }
    return stats_of(values);
  }

  // The pareto module's comparison over every front-producing run, by grid point.
  std::map<std::pair<std::string, std::string>, pareto::SolverSummary> hypervolume(
      std::string& md) {
    std::map<std::pair<std::string, std::string>, pareto::SolverSummary> out;
    std::vector<pareto::Front> fronts;
    for (const auto& r : runs_) {
      if (!r.has_front) continue;
      pareto::Front f = r.front;
      if (f.points.empty()) {
        // An infeasible marker keeps a run without points in the count (HV 0).
        pareto::FrontPoint p;
        p.solver = r.solver;
        p.scenario = label_of(r.parameters_hash);
        p.seed = r.seed;
        p.objectives = {0.0, 0.0};
        p.feasible = false;
        f.points.push_back(std::move(p));
      }
      fronts.push_back(std::move(f));
    }
    if (fronts.empty()) return out;
    try {
      const pareto::Comparison comparison = pareto::compare(fronts);
      pareto::write_comparison(comparison, dir_ / "hypervolume");
      for (const auto& s : comparison.solvers) out[{s.scenario, s.solver}] = s;
    } catch (const std::invalid_argument& e) {
      md += fmt::format("Hypervolume comparison not possible: {}\n\n", e.what());
    }
    return out;
  }

  // Family of a run: its cell kind, and for offline runs the mode.
  static std::string family(const Run& r) {
    if (r.kind != "offline") return r.kind;
    const auto it = r.metrics.find("offline_mode_planned");
    return it != r.metrics.end() && it->second != 0.0 ? "offline, planned" : "offline, clairvoyant";
  }

  // The feasible points of a run's front, minimised: (-f1, f2).
  static pareto::PointSet feasible_minimised(const Run& r) {
    std::vector<double> rows;
    for (const auto& p : r.front.points)
      if (p.feasible && std::isfinite(p.objectives[0]) && std::isfinite(p.objectives[1]))
        rows.insert(rows.end(), {-p.objectives[0], p.objectives[1]});
    return pareto::PointSet(2, std::move(rows));
  }

  // Hypervolume of the feasible points of `points` (minimised) against (0 bit/s/Hz, f2_ref):
  // points beyond the reference add nothing.
  static double hypervolume_to(const pareto::PointSet& points, double f2_reference_j) {
    std::vector<double> inside;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const auto p = points[k];
      if (p[0] < 0.0 && p[1] < f2_reference_j) inside.insert(inside.end(), {p[0], p[1]});
    }
    if (inside.empty()) return 0.0;
    const std::vector<double> reference{0.0, f2_reference_j};
    return pareto::hypervolume(pareto::PointSet(2, std::move(inside)), reference);
  }

  // Per run: its hypervolume as a share of the clairvoyant front's on the same realisation
  // (grid point and seed). The clairvoyant front is the non-dominated union of the feasible
  // points of every clairvoyant offline run there; runs without one are left out.
  std::map<std::string, double> hv_shares() const {
    std::map<std::string, double> share;
    std::string csv = "grid_point,solver,seed,hv,clairvoyant_hv,hv_share,f2_reference_j\n";
    for (const auto& g : groups_) {
      std::map<std::uint64_t, std::vector<double>> bound;  // seed -> minimised rows
      std::map<std::uint64_t, double> reference;
      for (const Run* r : runs_of(g)) {
        if (const auto it = r->metrics.find("hv_reference_f2_energy_j"); it != r->metrics.end())
          reference[r->seed] = it->second;
        if (family(*r) != "offline, clairvoyant") continue;
        const pareto::PointSet points = feasible_minimised(*r);
        for (std::size_t k = 0; k < points.size(); ++k) {
          const auto p = points[k];
          bound[r->seed].insert(bound[r->seed].end(), p.begin(), p.end());
        }
      }
      for (const Run* r : runs_of(g)) {
        if (!r->has_front || !bound.count(r->seed) || !reference.count(r->seed)) continue;
        const double f2_ref = reference.at(r->seed);
        const double hv_bound = hypervolume_to(pareto::PointSet(2, bound.at(r->seed)), f2_ref);
        if (!(hv_bound > 0.0)) continue;
        const double hv = hypervolume_to(feasible_minimised(*r), f2_ref);
        share[r->key] = hv / hv_bound;
        csv += fmt::format("{},{},{},{:.17g},{:.17g},{:.17g},{:.17g}\n", csv_field(g.label),
                           csv_field(r->solver), r->seed, hv, hv_bound, hv / hv_bound, f2_ref);
      }
    }
    write_file(dir_ / "hv_share.csv", csv);
    return share;
  }

  std::string summary_table(
      const std::map<std::pair<std::string, std::string>, pareto::SolverSummary>&) const {
    const std::map<std::string, double> share = hv_shares();
    std::string md =
        "| grid point | method | family | runs | budget | secrecy rate f1 (bit/s/Hz) | energy "
        "f2 (J/slot) | C6/C7 violation share | feasible runs | HV share of clairvoyant |\n"
        "|---|---|---|---:|---|---:|---:|---:|---:|---:|\n";
    bool any_share = false;
    for (const auto& g : groups_)
      for (const auto& [solver, runs] : by_solver(g)) {
        const Run& first = *runs.front();
        std::size_t feasible = 0, judged = 0;
        std::vector<double> shares;
        for (const Run* r : runs) {
          if (const auto it = share.find(r->key); it != share.end()) shares.push_back(it->second);
          if (!r->has_front) continue;
          ++judged;
          feasible += feasible_minimised(*r).size() > 0;
        }
        any_share = any_share || !shares.empty();
        std::string budget = "—";
        if (const Stats steps = metric(runs, "train_steps"); steps.n)
          budget = fmt::format("{:.0f} steps", steps.median);
        else if (const Stats ev = metric(runs, "evaluations"); ev.n)
          budget = fmt::format("{:.0f} evaluations", ev.median);
        const bool none_feasible = judged > 0 && feasible == 0;
        const Stats f1 = metric(runs, "f1_secrecy_bps_hz"), f2 = metric(runs, "f2_energy_j");
        md += fmt::format(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", g.label, solver, family(first),
            runs.size(), budget, none_feasible && f1.n == 0 ? "no feasible point" : median_iqr(f1),
            none_feasible && f2.n == 0 ? "no feasible point" : median_iqr(f2),
            median_iqr(metric(runs, "violation_share")),
            judged ? fmt::format("{}/{}{}", feasible, judged, none_feasible ? " (none)" : "") : "—",
            shares.empty() ? "—" : median_iqr(stats_of(shares)));
      }
    md +=
        "\nMedian [interquartile range] over seeds. f1, f2 and the violation share are those of "
        "the run's played episode (offline: the knee of its played front). A run is feasible when "
        "its front has a point that meets the one feasibility rule (docs/model.md): region, speed, "
        "C4 and C5 in every slot and C6/C7 violated in at most a share α of the slots. HV share: "
        "the run's hypervolume of feasible points against (0 bit/s/Hz, 1.1 × the UAVs' hover "
        "energy per slot) divided by that of the clairvoyant front on the same realisation (the "
        "non-dominated union of every clairvoyant offline run's feasible points; hv_share.csv per "
        "run); a run without a feasible point has share 0. Budget: training steps of a learner, "
        "problem evaluations of an offline solver.\n\n";
    if (!any_share)
      md +=
          "No HV share: the study has no clairvoyant offline run with a feasible point on the "
          "same realisations.\n\n";
    return md;
  }

  // A table with a row per grid point and solver: `row` returns the row, or nothing for a solver
  // without runs of its kind; without any row the whole table, header and note, is left out.
  template <class Row>
  std::string optional_table(std::string table, Row&& row, std::string_view note) const {
    bool any = false;
    for (const auto& g : groups_)
      for (const auto& [solver, runs] : by_solver(g))
        if (std::optional<std::string> line = row(g, solver, runs)) {
          table += *line;
          any = true;
        }
    return any ? table + std::string(note) : std::string{};
  }

  std::string constraint_table() const {
    return optional_table(
        "### Constraint fulfilment\n\n| grid point | solver | episodes | slots | C5 violated | C6 "
        "violated | C7 violated | out of region |\n|---|---|---:|---:|---:|---:|---:|---:|\n",
        [](const Group& g, const std::string& solver,
           const std::vector<const Run*>& runs) -> std::optional<std::string> {
          double slots = 0, c5 = 0, c6 = 0, c7 = 0, out = 0;
          std::size_t episodes = 0;
          for (const Run* r : runs) {
            if (!r->metrics.count("c6_violations")) continue;
            ++episodes;
            slots += r->metrics.at("slots");
            c5 += r->metrics.at("c5_violations");
            c6 += r->metrics.at("c6_violations");
            c7 += r->metrics.at("c7_violations");
            out += r->metrics.at("out_of_region_slots");
          }
          if (episodes == 0) return std::nullopt;
          auto pct = [&](double v) { return fmt::format("{:.1f} %", 100.0 * v / slots); };
          return fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", g.label, solver,
                             episodes, slots, pct(c5), pct(c6), pct(c7), pct(out));
        },
        "\nShare of slots in which each constraint was violated (docs/model.md).\n\n");
  }

  // The MDP's scalarised return (Eq. 19) of each played episode, the learners' objective; the deep
  // RL rows add what their training cost.
  std::string return_table() const {
    return optional_table(
        "### Scalarised return\n\n| grid point | solver | runs | tau_1 | return | training steps "
        "| training time (s) |\n|---|---|---:|---:|---:|---:|---:|\n",
        [](const Group& g, const std::string& solver,
           const std::vector<const Run*>& runs) -> std::optional<std::string> {
          const Stats ret = metric(runs, "scalarised_return");
          if (ret.n == 0) return std::nullopt;
          const Stats steps = metric(runs, "train_steps"), seconds = metric(runs, "train_s");
          return fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", g.label, solver, ret.n,
                             number(metric(runs, "weight_tau_1").mean), mean_ci(ret),
                             steps.n ? number(steps.mean) : "—",
                             seconds.n ? number(seconds.mean) : "—");
        },
        "\nSum over the episode's slots of (tau_1 R1 + (1 - tau_1) R2), Eq. 18-19 with the "
        "penalties, on each run's own seed; mean ± 95 % half-width over seeds.\n\n");
  }

  std::string latency_table() const {
    return optional_table(
        "### Decision latency\n\n| grid point | solver | runs | median (µs) | p95 (µs) | max (µs) "
        "|\n|---|---|---:|---:|---:|---:|\n",
        [](const Group& g, const std::string& solver,
           const std::vector<const Run*>& runs) -> std::optional<std::string> {
          const Stats median = metric(runs, "latency_median_us");
          if (median.n == 0) return std::nullopt;
          return fmt::format("| {} | {} | {} | {} | {} | {} |\n", g.label, solver, median.n,
                             number(median.mean), number(metric(runs, "latency_p95_us").mean),
                             number(metric(runs, "latency_max_us").max));
        },
        "\nWall time of one decision (the policy's act), mean over runs of each run's "
        "statistic; max is the largest over runs.\n\n");
  }

  void write_summary_csv() const {
    std::string csv = "experiment,grid_point,solver,metric,runs,mean,std,ci95,median,min,max\n";
    for (const auto& g : groups_)
      for (const auto& [solver, runs] : by_solver(g)) {
        std::set<std::string> names;
        for (const Run* r : runs)
          for (const auto& [name, value] : r->metrics) names.insert(name);
        for (const auto& name : names) {
          const Stats s = metric(runs, name);
          csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", csv_field(experiment_),
                             csv_field(g.label), csv_field(solver), name, s.n, s.mean, s.std, s.ci,
                             s.median, s.min, s.max);
        }
      }
    write_file(dir_ / "summary.csv", csv);
  }

  void export_fronts() const {
    for (const auto& r : runs_) {
      if (!r.has_front || r.front.points.empty()) continue;
      // The scenario column of every exported row is the scenario key that `ssmc solve`,
      // `ssmc evaluate` and the sweep cells write (pareto::scenario_key).
      pareto::Front front = r.front;
      for (auto& p : front.points) p.scenario = r.scenario_hash;
      write_file(dir_ / "fronts" / file_name(label_of(r.parameters_hash)) /
                     fmt::format("{}_seed{}.csv", file_name(r.solver), r.seed),
                 pareto::format_front_csv(front));
    }
  }

  void export_series() const {
    std::string curves = "grid_point,solver,seed,curve,x_name,x,y\n";
    for (const auto& c : store_.curves(experiment_)) {
      const Run& r = runs_[index_.at(c.run_key)];
      curves += fmt::format("{},{},{},{},{},{},{}\n", csv_field(label_of(r.parameters_hash)),
                            csv_field(r.solver), r.seed, c.curve, c.x_name, c.x, c.y);
    }
    write_file(dir_ / "curves.csv", curves);
    std::string evaluations = "grid_point,solver,seed,episode,step,f1_secrecy_bps_hz,f2_energy_j\n";
    const auto stored = store_.evaluations(experiment_);
    for (const auto& e : stored) {
      const Run& r = runs_[index_.at(e.run_key)];
      evaluations += fmt::format("{},{},{},{},{},{},{}\n", csv_field(label_of(r.parameters_hash)),
                                 csv_field(r.solver), r.seed, e.episode, e.step,
                                 e.f1_secrecy_bps_hz, e.f2_energy_j);
    }
    if (!stored.empty()) write_file(dir_ / "evaluations.csv", evaluations);
    for (const auto& t : store_.trajectories(experiment_)) {
      const Run& r = runs_[index_.at(t.run_key)];
      write_file(dir_ / "trajectories" / file_name(label_of(r.parameters_hash)) /
                     fmt::format("{}_seed{}.csv", file_name(r.solver), r.seed),
                 t.csv);
    }
  }

  ResultStore& store_;
  std::string experiment_;
  fs::path dir_;
  std::vector<Group> groups_;
  std::vector<Run> runs_;
  std::map<std::string, std::size_t> index_;
};

}  // namespace

void write_report(const fs::path& database, const fs::path& out_dir, const ReportOptions& options) {
  ResultStore store = ResultStore::open_existing(database);
  std::vector<std::string> experiments = options.experiments;
  if (experiments.empty())
    for (const auto& s : store.status()) experiments.push_back(s.experiment);
  // Each experiment's folder is its name under out_dir: a name that is empty, "." or ".." after
  // file_name (a store written by hand, or before study names were checked) would write the
  // report into out_dir itself or beside it. Refused before anything is written.
  for (const auto& experiment : experiments) {
    const std::string folder = file_name(experiment);
    if (folder.empty() || folder == "." || folder == "..")
      throw std::invalid_argument(fmt::format(
          "report: experiment {:?} of {}: not a plain folder name; its report folder would be "
          "--out {} itself or the folder above it (names must not be empty, \".\" or \"..\")",
          experiment, database.string(), out_dir.string()));
  }
  std::string index = fmt::format("# ssmc report\n\nFrom `{}`.\n\n", database.string());
  for (const auto& s : store.status()) {
    if (std::find(experiments.begin(), experiments.end(), s.experiment) == experiments.end())
      continue;
    index += fmt::format("- `{}`: {} of {} cells done, {} failed\n", s.experiment, s.done,
                         s.run_count, s.failed);
  }
  index += "\n";
  for (const auto& experiment : experiments) {
    ExperimentReport report(store, experiment, out_dir / file_name(experiment));
    const std::string section = report.write();
    index += section;
    if (options.console) *options.console << section;
  }
  fs::create_directories(out_dir);
  write_file(out_dir / "index.md", index);
}

}  // namespace ssmc::experiments
