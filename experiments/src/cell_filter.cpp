#include "ssmc/experiments/cell_filter.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <set>
#include <stdexcept>

namespace ssmc::experiments {

namespace {

// The JSON pointer of a dotted option key: "agent.mab" -> /agent/mab.
nlohmann::json::json_pointer option_pointer(const std::string& dotted) {
  std::string path;
  std::size_t start = 0;
  while (start <= dotted.size()) {
    const std::size_t dot = std::min(dotted.find('.', start), dotted.size());
    std::string token = dotted.substr(start, dot - start);
    // JSON pointer escapes (RFC 6901): ~ as ~0, / as ~1.
    std::string escaped;
    for (char c : token)
      escaped += c == '~' ? std::string("~0") : c == '/' ? "~1" : std::string(1, c);
    path += "/" + escaped;
    start = dot + 1;
  }
  return nlohmann::json::json_pointer(path);
}

// What `key` is for one cell; empty when the cell has no such key.
std::vector<nlohmann::json> cell_values(const Cell& cell, const std::string& key) {
  if (key == "solver") {
    const std::string label = cell.solver.substr(0, cell.solver.find('['));
    if (label == cell.solver) return {cell.solver};
    return {label, cell.solver};
  }
  if (key == "kind") return {cell.kind};
  if (key == "name") return {cell.name};
  if (key == "seed") return {cell.seed};
  if (cell.parameters.is_object() && cell.parameters.contains(key)) return {cell.parameters[key]};
  if (cell.options.is_object()) {
    const auto pointer = option_pointer(key);
    if (cell.options.contains(pointer)) return {cell.options[pointer]};
  }
  return {};
}

// Numbers by value (-74 matches -74.0), everything else as JSON.
bool same_value(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_number() && b.is_number()) return a.get<double>() == b.get<double>();
  return a == b;
}

bool value_matches(const nlohmann::json& cell_value, const std::string& text) {
  if (cell_value.is_string() && cell_value.get<std::string>() == text) return true;
  const nlohmann::json parsed = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  return !parsed.is_discarded() && same_value(parsed, cell_value);
}

bool condition_holds(const Cell& cell, const CellCondition& condition) {
  for (const auto& value : cell_values(cell, condition.key))
    for (const auto& text : condition.values)
      if (value_matches(value, text)) return true;
  return false;
}

std::string value_text(const nlohmann::json& value) {
  return value.is_string() ? value.get<std::string>() : value.dump();
}

// The keys a filter may use on these cells, for the error that names an unknown one.
std::string filter_keys(const std::vector<Cell>& cells) {
  std::set<std::string> keys;
  for (const auto& cell : cells) {
    for (const auto& [key, value] : cell.parameters.items()) keys.insert(key);
    if (cell.options.is_object())
      for (const auto& [key, value] : cell.options.items()) keys.insert(key);
  }
  std::string text = "solver, kind, name, seed";
  for (const auto& key : keys) text += ", " + key;
  return text;
}

}  // namespace

std::string CellFilter::describe() const {
  std::string text;
  for (const auto& condition : conditions) {
    if (!text.empty()) text += " ";
    text += condition.key + "=" + fmt::format("{}", fmt::join(condition.values, ","));
  }
  return text;
}

CellFilter parse_cell_filter(const std::vector<std::string>& terms, const std::string& where) {
  CellFilter filter;
  for (const auto& term : terms) {
    const std::size_t equals = term.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == term.size())
      throw std::invalid_argument(fmt::format(
          "{}: '{}' is not a selection: write key=value or key=v1,v2 (e.g. solver=ipopt,nsga2)",
          where, term));
    CellCondition condition{term.substr(0, equals), {}};
    const std::string values = term.substr(equals + 1);
    std::size_t start = 0;
    while (start <= values.size()) {
      const std::size_t comma = std::min(values.find(',', start), values.size());
      if (comma == start)
        throw std::invalid_argument(fmt::format(
            "{}: '{}' has an empty value: values are separated by single commas", where, term));
      condition.values.push_back(values.substr(start, comma - start));
      start = comma + 1;
    }
    filter.conditions.push_back(std::move(condition));
  }
  return filter;
}

std::vector<Cell> select_cells(const std::vector<Cell>& cells, const CellFilter& filter,
                               const std::string& where) {
  for (const auto& condition : filter.conditions) {
    std::set<std::string> present;
    for (const auto& cell : cells)
      for (const auto& value : cell_values(cell, condition.key)) present.insert(value_text(value));
    if (present.empty())
      throw std::invalid_argument(fmt::format("{}: no cell has the key '{}' (keys: {})", where,
                                              condition.key, filter_keys(cells)));
    for (const auto& text : condition.values) {
      const bool any = std::any_of(cells.begin(), cells.end(), [&](const Cell& cell) {
        return condition_holds(cell, CellCondition{condition.key, {text}});
      });
      if (!any)
        throw std::invalid_argument(fmt::format("{}: {}={} selects no cell (values of {}: {})",
                                                where, condition.key, text, condition.key,
                                                fmt::join(present, ", ")));
    }
  }
  std::vector<Cell> chosen;
  for (const auto& cell : cells)
    if (std::all_of(filter.conditions.begin(), filter.conditions.end(),
                    [&](const CellCondition& c) { return condition_holds(cell, c); }))
      chosen.push_back(cell);
  if (chosen.empty())
    throw std::invalid_argument(fmt::format(
        "{}: --only {} selects no cell: each value is present, but no cell has them all", where,
        filter.describe()));
  return chosen;
}

}  // namespace ssmc::experiments
