#include "ssmc/experiments/cell.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <stdexcept>

#include "ssmc/experiments/cell_kinds.hpp"
#include "ssmc/hash.hpp"

namespace ssmc::experiments {
namespace {

// Cartesian product of axes, first axis slowest; one empty assignment when there are no axes.
std::vector<nlohmann::json> assignments(const std::vector<GridAxis>& axes) {
  std::vector<nlohmann::json> out{nlohmann::json::object()};
  for (const auto& axis : axes) {
    std::vector<nlohmann::json> next;
    for (const auto& partial : out)
      for (const auto& value : axis.values) {
        nlohmann::json a = partial;
        a[axis.key] = value;
        next.push_back(std::move(a));
      }
    out = std::move(next);
  }
  return out;
}

// "name" or "name[key=value,key=value]" in axis order.
std::string variant_label(const SolverSpec& spec, const nlohmann::json& option_point) {
  if (spec.grid.empty()) return spec.label;
  std::string out = spec.label + "[";
  for (std::size_t k = 0; k < spec.grid.size(); ++k) {
    const auto& value = option_point.at(spec.grid[k].key);
    out += (k ? "," : "") + spec.grid[k].key + "=" +
           (value.is_string() ? value.get<std::string>() : value.dump());
  }
  return out + "]";
}

void merge(nlohmann::json& target, const nlohmann::json& values, const CellKind& kind, bool strict,
           const std::string& where) {
  for (auto it = values.begin(); it != values.end(); ++it) {
    const OptionSpec* option = kind.option(it.key());
    if (!option && strict)
      throw std::invalid_argument(fmt::format(
          "{}: option '{}' is not an option of cell kind '{}'; its options are {}", where, it.key(),
          kind.name,
          kind.options.empty() ? "none" : fmt::format("{}", fmt::join(kind.option_names(), ", "))));
    if (!option) continue;
    check_option_value(*option, *it, where);
    // Tables of options (the drl kind's `agent`) merge key by key, so a budget's entries and a
    // solver's own survive together.
    if (it->is_object() && target.contains(it.key()) && target[it.key()].is_object())
      target[it.key()].update(*it, /*merge_objects=*/true);
    else
      target[it.key()] = *it;
  }
}

// Every budget key must mean something to at least one kind, so a typo is not silently ignored.
void check_budget(const nlohmann::json& budget, const std::string& where) {
  for (auto it = budget.begin(); it != budget.end(); ++it) {
    bool used = false;
    for (const auto& kind : cell_kinds()) used = used || kind.option(it.key()) != nullptr;
    if (!used)
      throw std::invalid_argument(
          fmt::format("{}: '{}' is not an option of any cell kind", where, it.key()));
  }
}

void check_name(const CellKind& kind, const std::string& name, const std::string& where) {
  const auto names = kind.names();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw std::invalid_argument(
        fmt::format("{}: '{}' is not a name of kind '{}'; known names are {}", where, name,
                    kind.name, fmt::join(names, ", ")));
}

}  // namespace

Cell make_cell(const std::string& experiment, const Scenario& scenario,
               const std::string& kind_name, const std::string& name, const nlohmann::json& options,
               std::uint64_t seed) {
  const CellKind& kind = find_cell_kind(kind_name);
  if (!kind.unavailable.empty())
    throw std::invalid_argument(
        fmt::format("cell kind '{}' is not built: {}", kind.name, kind.unavailable));
  const std::string where = fmt::format("{}: solver '{}'", experiment, name);
  check_name(kind, name, where);
  Cell cell;
  cell.experiment = experiment;
  cell.parameters = nlohmann::json::object();
  cell.parameters_hash = hash_text(cell.parameters.dump());
  cell.scenario = scenario;
  cell.scenario_hash = scenario_hash(scenario);
  cell.kind = kind.name;
  cell.name = name;
  cell.solver = name;
  cell.options = nlohmann::json::object();
  merge(cell.options, options, kind, true, where);
  cell.seed = seed;
  cell.key = hash_text(
      fmt::format("{}\n{}\n{}\n{}", cell.experiment, cell.parameters_hash, cell.solver, seed));
  if (kind.check) kind.check(cell);
  return cell;
}

std::string hash_text(std::string_view text) {
  return fnv1a64_hex(text);
}

std::vector<Cell> expand_cells(const Study& study, std::vector<std::string>* skipped) {
  const std::string source = study.experiment();
  check_budget(study.budget, source + ": budget");
  check_budget(study.variant_budget,
               fmt::format("{}: {}.budget", source, variant_name(study.variant)));

  struct Variant {
    const SolverSpec* spec;
    std::string solver;
    nlohmann::json options;
  };
  std::vector<Variant> variants;
  for (const auto& spec : study.solvers) {
    const CellKind& kind = find_cell_kind(spec.kind);
    if (!kind.unavailable.empty()) {
      if (skipped)
        skipped->push_back(fmt::format("{}: solver '{}' left out: cell kind '{}' is not built ({})",
                                       source, spec.label, kind.name, kind.unavailable));
      continue;
    }
    const std::string where = fmt::format("{}: solver '{}'", source, spec.label);
    check_name(kind, spec.name, where);
    for (const auto& axis : spec.grid)
      if (!kind.option(axis.key))
        throw std::invalid_argument(fmt::format("{}: grid axis '{}' is not an option of kind '{}'",
                                                where, axis.key, kind.name));
    for (const auto& point : assignments(spec.grid)) {
      nlohmann::json options = nlohmann::json::object();
      merge(options, study.budget, kind, false, where);
      merge(options, spec.options, kind, true, where);
      merge(options, study.variant_budget, kind, false, where);
      merge(options, spec.variant_options, kind, true, where);
      merge(options, point, kind, true, where);
      variants.push_back({&spec, variant_label(spec, point), std::move(options)});
    }
  }

  std::vector<Cell> cells;
  std::set<std::string> keys;
  for (const auto& parameters : assignments(study.grid)) {
    const Scenario scenario = apply_assignment(study.base, parameters, source);
    const std::string parameters_hash = hash_text(parameters.dump());
    const std::string scenario_digest = scenario_hash(scenario);
    for (const auto& variant : variants)
      for (const auto seed : study.seeds) {
        Cell cell;
        cell.experiment = study.experiment();
        cell.parameters = parameters;
        cell.parameters_hash = parameters_hash;
        cell.scenario = scenario;
        cell.scenario_hash = scenario_digest;
        cell.kind = variant.spec->kind;
        cell.name = variant.spec->name;
        cell.solver = variant.solver;
        cell.options = variant.options;
        cell.seed = seed;
        cell.key = hash_text(
            fmt::format("{}\n{}\n{}\n{}", cell.experiment, parameters_hash, cell.solver, seed));
        if (!keys.insert(cell.key).second)
          throw std::logic_error("two cells of " + source + " share the key " + cell.key);
        // Seed-independent option checks, once per grid point and variant.
        if (seed == study.seeds.front())
          if (const CellKind& kind = find_cell_kind(cell.kind); kind.check) kind.check(cell);
        cells.push_back(std::move(cell));
      }
  }
  return cells;
}

}  // namespace ssmc::experiments
