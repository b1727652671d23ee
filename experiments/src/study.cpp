#include "ssmc/experiments/study.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "ssmc/toml_limits.hpp"

namespace ssmc::experiments {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& rule) {
  throw std::invalid_argument(fmt::format("{}: {}: {}", source, shown_in_message(key), rule));
}

nlohmann::json to_json(const toml::node& node) {
  if (auto* v = node.as_integer()) return v->get();
  if (auto* v = node.as_floating_point()) return v->get();
  if (auto* v = node.as_boolean()) return v->get();
  if (auto* v = node.as_string()) return v->get();
  if (auto* a = node.as_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (auto&& element : *a) out.push_back(to_json(element));
    return out;
  }
  if (auto* t = node.as_table()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto&& [key, value] : *t) out[std::string(key.str())] = to_json(value);
    return out;
  }
  throw std::invalid_argument("dates and times are not accepted in study files");
}

// Flattens nested tables of a grid into dotted keys; leaves must be non-empty arrays of scalars.
void collect_axes(const toml::table& table, const std::string& prefix, const std::string& where,
                  const std::string& source, std::vector<GridAxis>& axes) {
  for (auto&& [key_view, node] : table) {
    const std::string key =
        prefix.empty() ? std::string(key_view.str()) : prefix + "." + std::string(key_view.str());
    if (auto* sub = node.as_table()) {
      collect_axes(*sub, key, where, source, axes);
      continue;
    }
    const auto* array = node.as_array();
    if (!array || array->empty())
      fail(source, where + "." + key, "a grid axis must be a non-empty array of values");
    // Two equal axes or values would make two cells of the same key; they are named here, where
    // the study is read, rather than found as a collision of hashes when the cells are made.
    if (std::any_of(axes.begin(), axes.end(), [&](const auto& a) { return a.key == key; }))
      fail(source, where + "." + key,
           "the axis is given twice (a dotted and a quoted key are the same axis); give it once");
    GridAxis axis{key, {}};
    std::set<std::string> shown;
    for (auto&& element : *array) {
      if (element.is_array() || element.is_table())
        fail(source, where + "." + key, "grid values must be numbers, booleans or strings");
      nlohmann::json value = to_json(element);
      // As a solver variant's label shows it: 1 and "1" label the same cell.
      const std::string text = value.is_string() ? value.get<std::string>()
                               : value.is_number_float() && !std::isfinite(value.get<double>())
                                   ? fmt::format("{}", value.get<double>())
                                   : value.dump();
      if (!shown.insert(text).second)
        fail(source, where + "." + key,
             fmt::format("{} is given twice; the values of a grid axis must be distinct",
                         value.is_string() ? value.dump() : text));
      axis.values.push_back(std::move(value));
    }
    axes.push_back(std::move(axis));
  }
}

std::vector<std::uint64_t> read_seeds(const toml::node& node, const std::string& source,
                                      const std::string& key) {
  const auto* array = node.as_array();
  if (!array || array->empty()) fail(source, key, "expected a non-empty array of seeds");
  std::vector<std::uint64_t> seeds;
  for (auto&& element : *array) {
    const auto value = element.value<std::int64_t>();
    if (!element.is_integer() || !value || *value < 0)
      fail(source, key, "seeds must be non-negative integers");
    seeds.push_back(static_cast<std::uint64_t>(*value));
  }
  if (std::set<std::uint64_t>(seeds.begin(), seeds.end()).size() != seeds.size())
    fail(source, key, "seeds must be distinct");
  return seeds;
}

std::string read_string(const toml::table& t, const std::string& key, const std::string& source,
                        const std::string& where) {
  const auto* node = t.get(key);
  if (!node) fail(source, where + key, "required");
  if (!node->is_string()) fail(source, where + key, "expected a string");
  return *node->value<std::string>();
}

// A variant's axes over the full study's: an axis of the same key gets the variant's values; a new
// key is appended (last, so it varies fastest) only where `may_add` (the scenario grid: e.g. the
// reproduction's [paper.grid] jamming.alice_cancels = [false, true] runs both readings).
void replace_axes(std::vector<GridAxis>& axes, const std::vector<GridAxis>& replacements,
                  const std::string& source, const std::string& where, bool may_add) {
  for (const auto& r : replacements) {
    auto it = std::find_if(axes.begin(), axes.end(), [&](const auto& a) { return a.key == r.key; });
    if (it != axes.end()) {
      it->values = r.values;
    } else if (may_add) {
      axes.push_back(r);
    } else {
      fail(source, where + "." + r.key, "a variant may only replace axes of the full grid");
    }
  }
}

void merge_into(nlohmann::json& target, const nlohmann::json& source_values) {
  for (auto it = source_values.begin(); it != source_values.end(); ++it) target[it.key()] = *it;
}

}  // namespace

Scenario apply_assignment(const Scenario& base, const nlohmann::json& assignment,
                          const std::string& source_name) {
  Scenario scenario = base;
  for (auto it = assignment.begin(); it != assignment.end(); ++it) {
    // JSON writes nan and inf as null; the message shows them as they are.
    const std::string value = it->is_number_float() && !std::isfinite(it->get<double>())
                                  ? fmt::format("{}", it->get<double>())
                                  : it->dump();
    set_scenario_field(
        scenario, it.key(), *it,
        fmt::format("{} (grid {} = {})", source_name, key_in_message(it.key()), value));
  }
  return scenario;
}

namespace {

constexpr StudyVariant kVariants[] = {StudyVariant::quick, StudyVariant::paper};

void check_top_level_keys(const toml::table& root, const std::string& source) {
  static const std::set<std::string> known{"name",  "description", "scenario_file", "scenario",
                                           "grid",  "solver",      "seeds",         "budget",
                                           "quick", "paper"};
  for (auto&& [key, node] : root)
    if (!known.count(std::string(key.str())))
      fail(source, std::string(key.str()),
           fmt::format("unknown key; known keys are {}", fmt::join(known, ", ")));
}

// name, description, the base scenario with its overrides, the grid, the seeds and the budget.
void read_header(const toml::table& root, const std::string& source,
                 const std::filesystem::path& base_dir, Study& study) {
  study.name = read_string(root, "name", source, "");
  // The name is a folder of `ssmc report --out`: "." or ".." (or a control character) would put
  // the report beside or into --out rather than under it.
  const bool control = std::any_of(study.name.begin(), study.name.end(),
                                   [](char c) { return static_cast<unsigned char>(c) < 0x20; });
  if (study.name.empty() || study.name == "." || study.name == ".." || control ||
      study.name.find_first_of(" :/\\") != std::string::npos)
    fail(source, "name",
         fmt::format("{:?} must be a plain file name: non-empty, not \".\" or \"..\", without "
                     "spaces, ':', slashes or control characters",
                     study.name));
  if (root.contains("description"))
    study.description = read_string(root, "description", source, "");

  study.base = default_scenario();
  if (root.contains("scenario_file")) {
    const std::filesystem::path file = read_string(root, "scenario_file", source, "");
    study.base = load_scenario(file.is_absolute() ? file : base_dir / file);
  }
  if (const auto* overrides = root.get("scenario")) {
    if (!overrides->is_table()) fail(source, "scenario", "expected a table of scenario overrides");
    std::ostringstream os;
    os << *overrides->as_table();
    apply_toml(study.base, os.str(), source + " [scenario]");
  }
  if (const auto* grid = root.get("grid")) {
    if (!grid->is_table()) fail(source, "grid", "expected a table of axes");
    collect_axes(*grid->as_table(), "", "grid", source, study.grid);
  }
  if (!root.contains("seeds")) fail(source, "seeds", "required");
  study.seeds = read_seeds(*root.get("seeds"), source, "seeds");

  if (const auto* b = root.get("budget")) {
    if (!b->is_table()) fail(source, "budget", "expected a table");
    study.budget = to_json(*b);
  }
}

// The k-th [[solver]] table; `labels` collects the labels so far (each must be unique).
SolverSpec read_solver(const toml::table& t, std::size_t k, const std::string& source,
                       std::set<std::string>& labels) {
  const std::string where = fmt::format("solver[{}].", k);
  for (auto&& [key, node] : t) {
    const std::string name(key.str());
    if (name != "kind" && name != "name" && name != "label" && name != "options" && name != "grid")
      fail(source, where + name, "unknown key; known keys are kind, name, label, options, grid");
  }
  SolverSpec spec;
  spec.kind = read_string(t, "kind", source, where);
  spec.name = read_string(t, "name", source, where);
  spec.label = t.contains("label") ? read_string(t, "label", source, where) : spec.name;
  if (spec.label.empty() || spec.label.find_first_of(" [],=") != std::string::npos)
    fail(source, where + "label",
         fmt::format("'{}' must be non-empty without spaces, brackets, commas or '='", spec.label));
  if (!labels.insert(spec.label).second)
    fail(source, where + "label",
         fmt::format("'{}' is used twice; give each [[solver]] its own label", spec.label));
  spec.options = nlohmann::json::object();
  spec.variant_options = nlohmann::json::object();
  if (const auto* options = t.get("options")) {
    if (!options->is_table()) fail(source, where + "options", "expected a table");
    spec.options = to_json(*options);
  }
  if (const auto* grid = t.get("grid")) {
    if (!grid->is_table()) fail(source, where + "grid", "expected a table of axes");
    collect_axes(*grid->as_table(), "", where + "grid", source, spec.grid);
  }
  return spec;
}

// The solver of `label`, or a failure naming `key` with `rule`.
SolverSpec& solver_of_label(Study& study, std::string_view label, const std::string& source,
                            const std::string& key, const std::string& rule) {
  auto it = std::find_if(study.solvers.begin(), study.solvers.end(),
                         [&](const auto& s) { return s.label == label; });
  if (it == study.solvers.end()) fail(source, key, rule);
  return *it;
}

// The variant's table (e.g. [quick]) over the full study: its seeds, budget, grid values, solver
// list, per-label options and per-label option axes.
void apply_variant(const toml::table& table, const std::string& variant, const std::string& source,
                   Study& study) {
  for (auto&& [key, node] : table) {
    const std::string name(key.str());
    const std::string at = variant + "." + name;
    if (name == "seeds") {
      study.seeds = read_seeds(node, source, at);
    } else if (name == "budget") {
      if (!node.is_table()) fail(source, at, "expected a table");
      study.variant_budget = to_json(node);
    } else if (name == "grid") {
      if (!node.is_table()) fail(source, at, "expected a table of axes");
      std::vector<GridAxis> axes;
      collect_axes(*node.as_table(), "", at, source, axes);
      replace_axes(study.grid, axes, source, at, true);
    } else if (name == "solvers") {
      const auto* array = node.as_array();
      if (!array || array->empty()) fail(source, at, "expected a list of labels");
      std::vector<SolverSpec> kept;
      for (auto&& element : *array) {
        const auto label = element.value<std::string>();
        kept.push_back(solver_of_label(study, label ? *label : std::string(), source, at,
                                       "every entry must be the label of a [[solver]]"));
      }
      study.solvers = std::move(kept);
    } else if (name == "options" || name == "solver_grid") {
      if (!node.is_table()) fail(source, at, "expected a table per solver label");
      for (auto&& entry : *node.as_table()) {
        const std::string label(entry.first.str());
        const std::string key = fmt::format("{}.{}", at, label);
        const bool options = name == "options";
        const std::string rule = options ? "expected a table of options of a [[solver]] label"
                                         : "expected a table of option axes of a [[solver]] label";
        SolverSpec& spec = solver_of_label(study, label, source, key, rule);
        if (!entry.second.is_table()) fail(source, key, rule);
        if (options) {
          merge_into(spec.variant_options, to_json(entry.second));
        } else {
          std::vector<GridAxis> axes;
          collect_axes(*entry.second.as_table(), "", at, source, axes);
          replace_axes(spec.grid, axes, source, key, false);
        }
      }
    } else {
      fail(source, at,
           "unknown key; known keys are seeds, budget, grid, solvers, options, solver_grid");
    }
  }
}

}  // namespace

std::string_view variant_name(StudyVariant variant) {
  switch (variant) {
    case StudyVariant::full:
      return "full";
    case StudyVariant::quick:
      return "quick";
    case StudyVariant::paper:
      return "paper";
  }
  return "full";
}

StudyVariant parse_variant(std::string_view name, std::string_view where) {
  for (StudyVariant v : {StudyVariant::full, StudyVariant::quick, StudyVariant::paper})
    if (name == variant_name(v)) return v;
  throw std::invalid_argument(
      fmt::format("{}: '{}' is not a study variant; expected full, quick or paper", where, name));
}

Study parse_study(const std::string& text, const std::string& source, StudyVariant variant,
                  const std::filesystem::path& base_dir) {
  toml::table root;
  try {
    root = toml::parse(checked_toml(text, source), source);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(fmt::format("{}: line {}: not valid TOML: {}", source,
                                            e.source().begin.line, e.description()));
  }
  check_top_level_keys(root, source);
  Study study;
  study.variant = variant;
  study.source_text = text;
  read_header(root, source, base_dir, study);

  const auto* solvers = root.get("solver");
  if (!solvers || !solvers->is_array_of_tables() || solvers->as_array()->empty())
    fail(source, "solver", "at least one [[solver]] table is required");
  std::set<std::string> labels;
  for (std::size_t k = 0; k < solvers->as_array()->size(); ++k)
    study.solvers.push_back(
        read_solver(*solvers->as_array()->get(k)->as_table(), k, source, labels));

  // The chosen variant's table is applied; every other one present is applied to a copy and
  // dropped, so that a mistake in [paper] is reported by a run of the full study too.
  for (StudyVariant v : kVariants) {
    const std::string name(variant_name(v));
    const auto* table = root.get(name);
    if (!table) {
      if (v == variant)
        fail(source, name,
             fmt::format("this study has no [{}] table, so it has no {} variant", name, name));
      continue;
    }
    if (!table->is_table()) fail(source, name, "expected a table");
    if (v != variant) {
      Study scratch = study;
      apply_variant(*table->as_table(), name, source, scratch);
    }
  }
  if (variant != StudyVariant::full)
    apply_variant(*root.get(std::string(variant_name(variant)))->as_table(),
                  std::string(variant_name(variant)), source, study);
  return study;
}

Study load_study(const std::filesystem::path& path, StudyVariant variant) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::invalid_argument(fmt::format("{}: cannot read the study file", path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_study(text.str(), path.string(), variant, path.parent_path());
}

}  // namespace ssmc::experiments
