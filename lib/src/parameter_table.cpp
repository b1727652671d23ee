#include "ssmc/parameter_table.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

namespace ssmc {

std::string range_rule(const FieldSpec& f) {
  const bool has_min = std::isfinite(f.min);
  const bool has_max = std::isfinite(f.max);
  if (has_min && has_max)
    return fmt::format("must lie in {}{}, {}]", f.min_exclusive ? "(" : "[", f.min, f.max);
  if (has_min) return fmt::format("must be {} {}", f.min_exclusive ? ">" : ">=", f.min);
  if (has_max) return fmt::format("must be <= {}", f.max);
  return "must be a finite number";
}

bool in_field_range(const FieldSpec& f, double v) {
  if (!std::isfinite(v)) return false;
  if (f.min_exclusive ? !(v > f.min) : !(v >= f.min)) return false;
  return v <= f.max;
}

std::vector<std::string> FieldList::keys() const {
  std::vector<std::string> keys;
  for (const auto& f : fields_) keys.push_back(f.key);
  for (const auto& s : sections_) keys.push_back(s.key);
  return keys;
}

void check_field_ranges(const FieldList& fields, const std::string& prefix) {
  for (const FieldSpec& f : fields.fields()) {
    const std::string key = prefix.empty() ? f.key : prefix + "." + f.key;
    if (auto* d = std::get_if<double*>(&f.target)) {
      if (!in_field_range(f, **d))
        throw ScenarioError(fmt::format("{} = {}: {}", key, **d, range_rule(f)));
    } else if (auto* i = std::get_if<std::int64_t*>(&f.target)) {
      if (!in_field_range(f, static_cast<double>(**i)))
        throw ScenarioError(fmt::format("{} = {}: {}", key, **i, range_rule(f)));
    } else if (auto* c = std::get_if<std::size_t*>(&f.target)) {
      if (!in_field_range(f, static_cast<double>(**c)))
        throw ScenarioError(fmt::format("{} = {}: {}", key, **c, range_rule(f)));
    } else if (auto* n = std::get_if<int*>(&f.target)) {
      if (!in_field_range(f, static_cast<double>(**n)))
        throw ScenarioError(fmt::format("{} = {}: {}", key, **n, range_rule(f)));
    } else if (auto* s = std::get_if<std::string*>(&f.target)) {
      if (!f.choices.empty() &&
          std::find(f.choices.begin(), f.choices.end(), **s) == f.choices.end())
        throw ScenarioError(
            fmt::format("{} = \"{}\": must be one of {}", key, **s, fmt::join(f.choices, ", ")));
    } else if (auto* v = std::get_if<std::vector<double>*>(&f.target)) {
      for (std::size_t k = 0; k < (*v)->size(); ++k)
        if (!in_field_range(f, (**v)[k]))
          throw ScenarioError(fmt::format("{}[{}] = {}: {}", key, k, (**v)[k], range_rule(f)));
    }
  }
  for (const FieldSection& s : fields.sections())
    check_field_ranges(*s.fields, prefix.empty() ? s.key : prefix + "." + s.key);
}

}  // namespace ssmc
