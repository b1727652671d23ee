// `ssmc solve|evaluate|sweep|options|report` on ssmc::experiments (commands.hpp): `sweep` runs a
// study into a result database (resumable, local threads or MPI ranks; --status shows progress),
// `report` writes tables and CSV from a database.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "launcher.hpp"
#include "ssmc/atomic_file.hpp"
#include "ssmc/experiments/cell.hpp"
#include "ssmc/experiments/cell_kinds.hpp"
#include "ssmc/experiments/detail/sweep_ledger.hpp"
#include "ssmc/experiments/evaluate.hpp"
#include "ssmc/experiments/report.hpp"
#include "ssmc/experiments/result_store.hpp"
#include "ssmc/experiments/study.hpp"
#include "ssmc/experiments/sweep.hpp"
#include "ssmc/option_reader.hpp"
#include "ssmc/pareto/front.hpp"
#include "ssmc/scenario.hpp"

namespace ssmc::cli {

using namespace ssmc::experiments;

namespace {

struct SweepArguments {
  std::string study_file;
  std::string database = "results.db";
  std::size_t jobs = 0;
  bool quick = false;
  std::string variant = "full";
  bool status = false;
  bool mpi = false;
  bool silent = false;
  std::vector<std::string> only;
};

// --variant, with --quick as its shorthand for the quick variant.
StudyVariant chosen_variant(const SweepArguments& a) {
  const StudyVariant v = parse_variant(a.variant, "--variant");
  if (a.quick && v != StudyVariant::full && v != StudyVariant::quick)
    throw std::invalid_argument(
        fmt::format("--quick and --variant {}: choose one variant", a.variant));
  return a.quick ? StudyVariant::quick : v;
}

void print_status(const SweepArguments& a) {
  ResultStore store = ResultStore::open_existing(a.database);
  if (!a.study_file.empty()) {
    const Study study = load_study(a.study_file, chosen_variant(a));
    SweepOptions selection;
    selection.only = parse_cell_filter(a.only, "--only");
    const auto cells = experiments::detail::cells_to_sweep(study, selection).cells;
    const auto done = store.done_keys(study.experiment());
    std::size_t finished = 0;
    for (const auto& c : cells) finished += done.count(c.key);
    std::cout << fmt::format("{}: {} of {} cells done, {} to run{}\n", study.experiment(), finished,
                             cells.size(), cells.size() - finished,
                             a.only.empty() ? "" : " (of those --only selects)");
    return;
  }
  const auto status = store.status();
  if (status.empty()) std::cout << a.database << ": no experiments yet\n";
  for (const auto& s : status)
    std::cout << fmt::format("{}: {} of {} cells done, {} failed (retried by the next sweep)\n",
                             s.experiment, s.done, s.run_count, s.failed);
}

// Whether the sweep needs the drl cell kind: its study has a solver of that kind (whatever --only
// selects, as the cells are expanded before they are selected). A study that cannot be read is
// left to the sweep, which says why, except under MPI: a rank may lack the study file that rank
// 0 sends to every rank, and the deep-RL program runs every study.
bool sweep_needs_deep_rl(const SweepArguments& a) {
  if (a.study_file.empty()) return false;
  std::optional<Study> study;
  try {
    study = load_study(a.study_file, chosen_variant(a));
  } catch (const std::exception&) {
    return a.mpi || launched_under_mpi();
  }
  return std::any_of(study->solvers.begin(), study->solvers.end(),
                     [](const SolverSpec& s) { return s.kind == "drl"; });
}

void run_sweep_command(const SweepArguments& a) {
  if (a.status) return print_status(a);
  if (a.study_file.empty())
    throw std::invalid_argument("sweep: a study FILE is required (or --status)");
  SweepOptions options;
  options.jobs = a.jobs;
  options.log = a.silent ? nullptr : &std::cerr;
  options.only = parse_cell_filter(a.only, "--only");
  const StudyVariant variant = chosen_variant(a);
  SweepSummary summary;
  bool root = true;
  if (a.mpi || launched_under_mpi()) {
    summary = run_sweep_mpi(a.study_file, variant, a.database, options, root);
  } else {
    summary = run_sweep(load_study(a.study_file, variant), a.database, options);
  }
  if (!root) return;
  std::cout << fmt::format(
      "{} cells: {} done before, {} run now, {} failed, {} done by another sweep; {:.1f} s\n",
      summary.cells, summary.already_done, summary.done, summary.failed, summary.done_elsewhere,
      summary.wall_s);
  if (summary.failed > 0)
    throw std::runtime_error(
        fmt::format("{} cell(s) failed; see the log above and the runs table", summary.failed));
}

struct SolveArguments {
  std::string solver, scenario, out, mode = "clairvoyant", hessian = "exact";
  std::uint64_t seed = 1;
  std::size_t points = 11, budget = 20000, population = 100;
  int max_iterations = 3000;
  std::vector<std::string> settings;  // --set key=value
};

// `ssmc solve` is one cell of the offline kind of the method registry: its options are checked
// as a study's are, and its front rows are those a sweep stores for the same (solver, seed).
void run_solve_command(const SolveArguments& a) {
  nlohmann::json options = {{"mode", a.mode},
                            {"points", a.points},
                            {"budget_evaluations", a.budget},
                            {"population", a.population},
                            {"max_evaluations_per_point", a.max_iterations},
                            {"hessian", a.hessian}};
  // The same key=value syntax as ssmc train --set (ssmc/option_reader.hpp); the cell kind checks
  // the values as it checks a study's.
  // An option with a flag of its own is given with the flag: --set would override it silently
  // (`--set mode=planned` solved planned while the summary line said clairvoyant).
  static const std::map<std::string, std::string> own_flags{
      {"mode", "--mode"},
      {"points", "--points"},
      {"budget_evaluations", "--budget"},
      {"population", "--population"},
      {"max_evaluations_per_point", "--max-iterations"},
      {"hessian", "--hessian"}};
  for (const auto& assignment : a.settings) {
    const nlohmann::json patch = parse_assignment(assignment, "--set");
    for (auto it = patch.begin(); it != patch.end(); ++it)
      if (const auto flag = own_flags.find(it.key()); flag != own_flags.end())
        throw std::invalid_argument(
            fmt::format("--set {}=...: {} has an option of its own; give it with {}", it.key(),
                        it.key(), flag->second));
    options.merge_patch(patch);
  }
  const Cell cell = make_cell("solve", load_scenario_or_default(a.scenario), "offline", a.solver,
                              options, a.seed);
  const CellResult result = run_cell(cell);
  const pareto::Front& front = *result.front;
  std::size_t feasible = 0;
  auto extra = [](const pareto::FrontPoint& p, const char* key) {
    const std::string* v = p.extra(key);
    return v ? *v : std::string("—");
  };
  for (const auto& p : front.points) {
    feasible += p.feasible;
    std::cout << fmt::format(
        "{:<12} {:<16} played: f1={:.6f} bit/s/Hz  f2={:.4f} J  violation_share={}  {}  "
        "(solver: violation={} {} it={} ev={} {}s)\n",
        a.solver, extra(p, "label"), p.objectives[0], p.objectives[1], extra(p, "violation_share"),
        p.feasible ? "feasible" : "INFEASIBLE", extra(p, "violation"), extra(p, "status"),
        extra(p, "iterations"), extra(p, "evaluations"), extra(p, "seconds"));
  }
  std::cout << fmt::format("{} ({}): {} points, {} feasible when played, {:.0f} evaluations\n",
                           a.solver, a.mode, front.points.size(), feasible,
                           result.metrics.at("evaluations"));
  std::filesystem::create_directories(a.out);
  pareto::write_front_csv(std::filesystem::path(a.out) / "front.csv", front);
  std::cout << "wrote " << (std::filesystem::path(a.out) / "front.csv").string() << "\n";
}

struct EvaluateArguments {
  EvaluateRequest request;
  std::string out;
  double report_tau_1 = 0.5;
  bool trajectories = false;
};

// `ssmc evaluate`: one cell of the policy or drl kind on the fixed evaluation seeds.
void run_evaluate_command(const EvaluateArguments& a) {
  const Evaluated e = evaluate_method(a.request);
  const std::filesystem::path out(a.out);
  std::filesystem::create_directories(out);
  for (const auto& p : e.front.points) {
    if (e.environment != "ssmc") {
      std::cout << fmt::format("{} on {}: mean return {:.6g} over {} episodes\n", e.method,
                               e.environment, p.objectives[0], a.request.episodes);
      continue;
    }
    std::cout << fmt::format(
        "{}{}: f1_secrecy_bps_hz {:.6g}, f2_energy_j {:.6g}, violation_share {}, {} ({} "
        "episodes)\n",
        e.method, std::isnan(p.weight) ? "" : fmt::format(" at tau_1 {:.2f}", p.weight),
        p.objectives[0], p.objectives[1], *p.extra("violation_share"),
        p.feasible ? "feasible" : "infeasible", *p.extra("episodes"));
  }
  if (e.environment == "ssmc") {
    // Eq. 19 at one weight for every method, whatever weight an agent settled on (TransSAC's MAB).
    const double r1 = e.metrics.at("reward_secrecy_sum"), r2 = e.metrics.at("reward_energy_sum");
    std::cout << fmt::format(
        "mean return (R1, R2) ({:.6g}, {:.6g}), scalarised at tau_1 {:.2f}: {:.6g}\n", r1, r2,
        a.report_tau_1, a.report_tau_1 * r1 + (1.0 - a.report_tau_1) * r2);
  }
  if (const auto it = e.metrics.find("selected_at_env_steps"); it != e.metrics.end())
    std::cout << fmt::format("agent of {:.0f} environment steps\n", it->second);
  pareto::write_front_csv(out / "front.csv", e.front);
  std::cout << "front written to " << (out / "front.csv").string() << "\n";
  if (!a.trajectories) return;
  if (e.environment != "ssmc")
    throw std::invalid_argument("evaluate: --trajectories needs an agent of the ssmc environment");
  for (std::size_t k = 0; k < e.trajectories_csv.size(); ++k) {
    const std::filesystem::path file = out / fmt::format("trajectory_{}.csv", k);
    write_file_atomically(file, e.trajectories_csv[k]);
    std::cout << "wrote " << file.string() << "\n";
  }
}

std::string offline_solver_names() {
  std::string text;
  for (const auto& name : find_cell_kind("offline").names())
    text += (text.empty() ? "" : "|") + name;
  return text;
}

}  // namespace

void add_experiments_commands(CLI::App& app, const Launcher& launcher) {
  if (find_cell_kind("offline").unavailable.empty()) {
    auto solve = std::make_shared<SolveArguments>();
    CLI::App* cmd = app.add_subcommand(
        "solve", "Solve the SSMCMOP of one realisation with an offline solver (one offline cell)");
    cmd->add_option("--solver", solve->solver, offline_solver_names())->required();
    cmd->add_option("--scenario", solve->scenario, "scenario file (default: embedded defaults)");
    cmd->add_option("--seed", solve->seed, "realisation seed")->capture_default_str();
    cmd->add_option("--mode", solve->mode,
                    "clairvoyant: the solver sees the realisation (the bound); planned: only the "
                    "forecast, its trajectory then played open loop on the realised episode")
        ->capture_default_str();
    cmd->add_option("--points", solve->points, "points of a gradient sweep")->capture_default_str();
    cmd->add_option("--budget", solve->budget, "evaluations of a swarm/evolutionary run")
        ->capture_default_str();
    cmd->add_option("--population", solve->population, "swarm/population size")
        ->capture_default_str();
    cmd->add_option("--max-iterations", solve->max_iterations,
                    "per point of a sweep: Ipopt max_iter, NLopt maxeval")
        ->capture_default_str();
    cmd->add_option("--hessian", solve->hessian,
                    "Ipopt: exact (the SSMCMOP's Lagrangian Hessian) or limited-memory (L-BFGS)")
        ->check(CLI::IsMember({"exact", "limited-memory"}))
        ->capture_default_str();
    cmd->add_option("--set", solve->settings,
                    "any other option of the offline kind, key=value (repeatable), e.g. "
                    "archive_size=50 or nsga2.crossover_probability=0.9 (ssmc options offline)");
    cmd->add_option("--out", solve->out, "output folder for front.csv")->required();
    cmd->callback([solve] { run_solve_command(*solve); });
  }
  auto eval = std::make_shared<EvaluateArguments>();
  CLI::App* eval_cmd = app.add_subcommand(
      "evaluate",
      "Judge a trained agent (or a scripted policy) on the fixed evaluation seeds and write its "
      "front (one cell of the method registry)");
  auto* from_checkpoint = eval_cmd->add_option("--checkpoint", eval->request.checkpoint,
                                               "DIR/best or DIR/checkpoint of ssmc train");
  auto* from_policy = eval_cmd->add_option(
      "--policy", eval->request.policy,
      "a scripted policy instead: " +
          fmt::format("{}", fmt::join(find_cell_kind("policy").names(), ", ")));
  from_checkpoint->excludes(from_policy);
  eval_cmd->add_option("--scenario", eval->request.scenario,
                       "scenario TOML of --policy (default scenario when absent)");
  eval_cmd
      ->add_option("--episodes", eval->request.episodes,
                   "episodes on the fixed evaluation seeds, pooled into one row per weight")
      ->capture_default_str();
  eval_cmd
      ->add_option("--report-weight", eval->report_tau_1,
                   "tau_1 the mean return is also scalarised with (Eq. 19)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  eval_cmd->add_option("--out", eval->out, "output folder (front.csv)")->required();
  eval_cmd->add_flag("--trajectories", eval->trajectories,
                     "also write trajectory_K.csv of each evaluation episode (ssmc)");
  eval_cmd->callback([eval, &launcher] {
    if (launcher.hands_over() && !eval->request.checkpoint.empty()) launcher.hand_over();
    run_evaluate_command(*eval);
  });

  auto args = std::make_shared<SweepArguments>();
  CLI::App* sweep = app.add_subcommand(
      "sweep", "Run a study file into a result database; finished cells are skipped on re-runs");
  sweep->add_option("file", args->study_file, "Study file (experiments/studies/*.toml)");
  sweep->add_option("--db", args->database, "SQLite result database (created if missing)")
      ->capture_default_str();
  sweep->add_option("--jobs,-j", args->jobs, "Worker threads (default: the number of cores)");
  sweep
      ->add_option("--variant", args->variant,
                   "Study variant: full (the file's tables), quick (minutes) or paper (the "
                   "reproduction's budget)")
      ->capture_default_str();
  sweep->add_flag("--quick", args->quick, "Run the study's quick variant (--variant quick)");
  sweep->add_flag("--status", args->status, "Show progress instead of running");
  sweep->add_flag("--mpi", args->mpi,
                  "Distribute over MPI ranks (automatic under mpirun); rank 0 owns the database");
  sweep->add_flag("--silent", args->silent, "No line per finished cell on stderr");
  sweep->add_option("--only", args->only,
                    "Run (or show --status of) only the cells with key=v1,v2 (repeatable, all must "
                    "hold): keys solver, kind, name, seed, a grid key such as "
                    "jamming.alice_cancels, or a solver option such as mode");
  sweep->callback([args, &launcher] {
    if (launcher.hands_over() && sweep_needs_deep_rl(*args)) launcher.hand_over();
    run_sweep_command(*args);
  });

  auto kind = std::make_shared<std::string>();
  CLI::App* options = app.add_subcommand(
      "options",
      "Every option of every cell kind (solvers, learners, policies) with its type, "
      "default, range and meaning, as Markdown (docs/options.md)");
  options->add_option("kind", *kind, "Only this cell kind: policy, reference, offline, drl");
  options->callback([kind, &launcher] {
    // Every kind's listing includes the drl kind's, whose agent tables only the deep-RL part has.
    if (launcher.hands_over() && (kind->empty() || *kind == "drl")) launcher.hand_over();
    std::cout << options_reference(*kind);
  });

  auto report_db = std::make_shared<std::string>();
  auto report_out = std::make_shared<std::string>("report");
  auto experiments = std::make_shared<std::vector<std::string>>();
  CLI::App* report = app.add_subcommand(
      "report", "Markdown and CSV tables, fronts and curves from a result database");
  report->add_option("--db", *report_db, "SQLite result database")->required();
  report->add_option("--out", *report_out, "Output folder")->capture_default_str();
  report->add_option("--experiment", *experiments, "Only these experiments (repeatable)");
  report->callback([=] {
    ReportOptions options;
    options.experiments = *experiments;
    options.console = &std::cout;
    write_report(*report_db, *report_out, options);
    std::cout << "report written to " << *report_out << "/index.md\n";
  });
}

}  // namespace ssmc::cli
