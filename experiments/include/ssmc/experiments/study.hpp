#pragma once
// One study of the paper as a runnable experiment file (docs/experiments.md, "Study files"): a base
// scenario (the embedded default or a scenario file, plus a [scenario] table of overrides), a
// [grid] of scenario parameters, a list of [[solver]] entries (kind, name, options, an optional
// grid of their own options), seeds, shared [budget] values, and variant tables: [quick] turns the
// full study into one that finishes in minutes, [paper] into the budget of the reproduction.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "ssmc/scenario.hpp"

namespace ssmc::experiments {

// One axis of a grid: a dotted key and the values it takes, in file order.
struct GridAxis {
  std::string key;
  std::vector<nlohmann::json> values;
};

// Which form of a study runs: the file's top-level tables alone (`full`), or them with one
// variant table applied over them ([quick] or [paper]).
enum class StudyVariant { full, quick, paper };
// "full", "quick", "paper".
std::string_view variant_name(StudyVariant variant);
// The variant of a name; throws std::invalid_argument naming `where`, the value and the names.
StudyVariant parse_variant(std::string_view name, std::string_view where);

struct SolverSpec {
  std::string kind;                // a cell kind: policy, reference, offline, drl
  std::string name;                // within the kind: greedy, ipopt, transsac, ...
  std::string label;               // unique in the study; defaults to name
  nlohmann::json options;          // object: the kind's options, as written
  nlohmann::json variant_options;  // object: [<variant>.options.<label>], applied last
  std::vector<GridAxis> grid;      // axes over the kind's options (e.g. actor_learning_rate)
};

struct Study {
  std::string name;
  std::string description;
  StudyVariant variant = StudyVariant::full;
  Scenario base;               // the scenario every grid point starts from, overrides applied
  std::vector<GridAxis> grid;  // scenario keys "section.field"
  std::vector<SolverSpec> solvers;
  std::vector<std::uint64_t> seeds;
  // [budget], then [<variant>.budget]: values each kind takes when it knows the key. Precedence,
  // low to high: budget, the solver's options, <variant>.budget, <variant>.options.<label>.
  nlohmann::json budget = nlohmann::json::object();
  nlohmann::json variant_budget = nlohmann::json::object();
  std::string source_text;  // the file as read, stored with the experiment

  // The experiment's key in the result store: "<name>", "<name>:quick" or "<name>:paper".
  std::string experiment() const {
    return variant == StudyVariant::full ? name : name + ":" + std::string(variant_name(variant));
  }
};

// Throws std::invalid_argument naming the file, the key and the rule (ssmc::ScenarioError for the
// scenario parts). A relative scenario_file is read relative to the study file's folder.
// A study file without the variant's table is refused for that variant.
Study parse_study(const std::string& toml_text, const std::string& source_name,
                  StudyVariant variant, const std::filesystem::path& base_dir = {});
Study load_study(const std::filesystem::path& path, StudyVariant variant);

// The scenario of one grid point: `base` with each (dotted key, value) applied and validated.
Scenario apply_assignment(const Scenario& base, const nlohmann::json& assignment,
                          const std::string& source_name);

}  // namespace ssmc::experiments
