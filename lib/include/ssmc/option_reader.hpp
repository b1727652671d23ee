#pragma once
// One reader for every options type that declares its fields once with describe(FieldList&) —
// the scenario's sections, the deep-RL agent, the offline solvers and their algorithms' own
// parameters (docs/options.md). TOML (scenario and study files), JSON (study options as stored,
// checkpoints) and `key=value` text (`--set`) go through the same conversion and range checks, so
// that all three give the same one-line errors: "<source>: <where>.<key> = <value>: <rule>".
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "ssmc/parameter_table.hpp"

namespace ssmc {

// Applies a JSON object onto `fields` and its sections; unknown keys, wrong types and values out
// of range are refused with ScenarioError naming `source`, the dotted key and the rule.
void read_fields(const nlohmann::json& object, const FieldList& fields, const std::string& where,
                 const std::string& source);

// One `key=value`, the key dotted into sections (nsga2.crossover_probability=0.9). The value is
// read in TOML syntax (0.5, true, "text", [0.3, 0.7]); a bare word is text, and a list of numbers
// may leave out its brackets (weights=0.3,0.7).
void read_assignment(std::string_view assignment, const FieldList& fields, const std::string& where,
                     const std::string& source);

// One `key=value` as the nested JSON object read_assignment reads ({"nsga2":
// {"crossover_probability": 0.9}}), for a caller that gathers options as JSON (`ssmc solve --set`).
// `fields`, when given, types the value (a list without brackets); throws ScenarioError naming
// `source` without '='.
nlohmann::json parse_assignment(std::string_view assignment, const std::string& source,
                                const FieldList* fields = nullptr);

// The fields' current values, sections as nested objects (what read_fields reads back).
nlohmann::json fields_to_json(const FieldList& fields);

// A Markdown table of the fields — key, type, default, range, what it is — then one table per
// section, for the docs and `--help` (generated, so that they cannot drift from the code).
std::string fields_markdown(const FieldList& fields, const std::string& where);

}  // namespace ssmc
