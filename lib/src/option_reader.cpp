#include "ssmc/option_reader.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>
#include <vector>

#include "ssmc/detail/toml_fields.hpp"
#include "ssmc/toml_limits.hpp"

namespace ssmc {
namespace detail {

std::string toml_type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date or time";
  }
}

std::string toml_line_of(const toml::node& n) {
  const auto& src = n.source();
  return src.begin.line ? fmt::format(" (line {})", src.begin.line) : std::string{};
}

std::string TomlDocument::written(const toml::node& n) const {
  const toml::source_region& r = n.source();
  if (text.empty() || !r.begin.line || r.end.line != r.begin.line || r.end.column <= r.begin.column)
    return {};
  std::size_t offset = 0;
  for (toml::source_index line = 1; line < r.begin.line; ++line) {
    offset = text.find('\n', offset);
    if (offset == std::string_view::npos) return {};
    ++offset;
  }
  const std::size_t first = offset + r.begin.column - 1;
  const std::size_t count = r.end.column - r.begin.column;
  if (first + count > text.size()) return {};
  return std::string(text.substr(first, count));
}

std::string TomlDocument::quote(const std::string& key, const toml::node& n, double parsed) const {
  std::string value = written(n);
  if (value.empty()) value = fmt::format("{}", parsed);
  return fmt::format("{} = {}{}", key, value, toml_line_of(n));
}

namespace {

// 2^63: the 64-bit integers are [-2^63, 2^63).
constexpr double kInt64Limit = 9223372036854775808.0;

// A real-valued key. TOML floats are taken as parsed once finite (inf and nan are refused); a
// TOML integer must have an exact double: an integer beyond 2^53 would silently become another
// number.
double read_real(const toml::node& n, const std::string& key, const TomlDocument& doc) {
  if (const auto* f = n.as_floating_point()) {
    const double v = f->get();
    if (!std::isfinite(v))
      throw ScenarioError(
          fmt::format("{}: {}: must be a finite number", doc.name, doc.quote(key, n, v)));
    return v;
  }
  const std::int64_t i = n.as_integer()->get();
  const double v = static_cast<double>(i);
  if (i > kExactIntegerLimit || i < -kExactIntegerLimit)
    throw ScenarioError(fmt::format(
        "{}: {}: an integer beyond 2^53 = 9007199254740992 in magnitude has no exact double; "
        "write it as a float (with a decimal point or an exponent) to take the nearest double",
        doc.name, doc.quote(key, n, v)));
  return v;
}

// An integer key: a TOML integer, or a float that is a whole number inside the field's range and
// inside the 64-bit integers (so that the conversion is exact and defined).
std::int64_t read_integer(const toml::node& n, const FieldSpec& spec, const std::string& key,
                          const TomlDocument& doc) {
  if (const auto* i = n.as_integer()) return i->get();
  const double v = n.as_floating_point()->get();
  if (!std::isfinite(v) || std::floor(v) != v)
    throw ScenarioError(fmt::format("{}: {}: expected an integer (a whole number), got {}",
                                    doc.name, doc.quote(key, n, v),
                                    std::isfinite(v) ? "a fraction" : "a non-finite number"));
  const bool bounded = std::isfinite(spec.min) && std::isfinite(spec.max);
  if (bounded && !(v >= spec.min && v <= spec.max))
    throw ScenarioError(fmt::format("{}: {}: must be a whole number in [{}, {}]", doc.name,
                                    doc.quote(key, n, v), spec.min, spec.max));
  if (!(v >= -kInt64Limit && v < kInt64Limit))
    throw ScenarioError(
        fmt::format("{}: {}: must be a whole number that fits in 64 bits, [-2^63, 2^63)", doc.name,
                    doc.quote(key, n, v)));
  return static_cast<std::int64_t>(v);
}

// A whole number into a narrower integer (a count, an int): refused before the conversion when
// it lies outside the field's range, so that -1 never becomes a count of 2^64 - 1.
template <class T>
T narrowed(std::int64_t v, const FieldSpec& spec, const std::string& key, const TomlDocument& doc) {
  if (!in_field_range(spec, static_cast<double>(v)))
    throw ScenarioError(fmt::format("{}: {} = {}: {}", doc.name, key, v, range_rule(spec)));
  return static_cast<T>(v);
}

}  // namespace

void apply_toml_fields(const toml::table& table, const FieldList& fields, const std::string& where,
                       const TomlDocument& doc) {
  const std::string& source = doc.name;
  for (auto&& entry : table) {
    // Not a structured binding: the lambdas below capture `node`, which clang before 16 refuses
    // for a binding (P1091R3), and the fuzz build (docs/reliability.md) is clang 14.
    const std::string key(entry.first.str());
    const toml::node& node = entry.second;
    const std::string full = where.empty() ? key : where + "." + key;
    auto type_error = [&](const char* expected) {
      return ScenarioError(fmt::format("{}: {}{}: expected {}, got {}", source, full,
                                       toml_line_of(node), expected, toml_type_name(node)));
    };
    const FieldSpec* spec = fields.field(key);
    if (!spec) {
      if (const FieldSection* section = fields.section(key)) {
        if (!node.is_table()) throw type_error("a table");
        apply_toml_fields(*node.as_table(), *section->fields, full, doc);
        continue;
      }
      throw ScenarioError(fmt::format("{}: {}{}: unknown key; known keys of [{}] are {}", source,
                                      shown_in_message(full), toml_line_of(node), where,
                                      fmt::join(fields.keys(), ", ")));
    }
    std::visit(
        [&](auto* target) {
          using T = std::remove_pointer_t<decltype(target)>;
          if constexpr (std::is_same_v<T, double>) {
            if (!node.is_number()) throw type_error("a number");
            *target = read_real(node, full, doc);
          } else if constexpr (std::is_same_v<T, std::int64_t>) {
            if (!node.is_number()) throw type_error("an integer");
            *target = read_integer(node, *spec, full, doc);
          } else if constexpr (std::is_same_v<T, std::size_t> || std::is_same_v<T, int>) {
            if (!node.is_number()) throw type_error("an integer");
            *target = narrowed<T>(read_integer(node, *spec, full, doc), *spec, full, doc);
          } else if constexpr (std::is_same_v<T, bool>) {
            if (!node.is_boolean()) throw type_error("true or false");
            *target = node.value<bool>().value();
          } else if constexpr (std::is_same_v<T, std::string>) {
            if (!node.is_string()) throw type_error("a string");
            *target = node.value<std::string>().value();
          } else {
            if (!node.is_array()) throw type_error("an array of numbers");
            std::vector<double> values;
            const toml::array& array = *node.as_array();
            for (std::size_t k = 0; k < array.size(); ++k) {
              if (!array[k].is_number()) throw type_error("an array of numbers");
              values.push_back(read_real(array[k], fmt::format("{}[{}]", full, k), doc));
            }
            *target = std::move(values);
          }
        },
        spec->target);
  }
  try {
    check_field_ranges(fields, where);
  } catch (const ScenarioError& e) {
    throw ScenarioError(fmt::format("{}: {}", source, e.what()));
  }
}

}  // namespace detail

namespace {

// A JSON value as a TOML node, so that JSON input goes through the TOML reader's rules.
void insert_json(toml::table& table, const std::string& key, const nlohmann::json& value,
                 const std::string& full, const std::string& source);

void push_json(toml::array& array, const nlohmann::json& value, const std::string& full,
               const std::string& source) {
  if (value.is_object()) {
    toml::table sub;
    for (const auto& [k, v] : value.items()) insert_json(sub, k, v, full + "." + k, source);
    array.push_back(std::move(sub));
  } else if (value.is_array()) {
    toml::array sub;
    for (std::size_t k = 0; k < value.size(); ++k)
      push_json(sub, value[k], fmt::format("{}[{}]", full, k), source);
    array.push_back(std::move(sub));
  } else if (value.is_boolean()) {
    array.push_back(value.get<bool>());
  } else if (value.is_number_integer() && !value.is_number_unsigned()) {
    array.push_back(value.get<std::int64_t>());
  } else if (value.is_number_unsigned()) {
    const auto u = value.get<std::uint64_t>();
    if (u <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
      array.push_back(static_cast<std::int64_t>(u));
    else
      array.push_back(static_cast<double>(u));  // refused as "fits in 64 bits" where an integer
  } else if (value.is_number()) {
    array.push_back(value.get<double>());
  } else if (value.is_string()) {
    array.push_back(value.get<std::string>());
  } else {
    throw ScenarioError(fmt::format("{}: {} = {}: not a value", source, full, value.dump()));
  }
}

void insert_json(toml::table& table, const std::string& key, const nlohmann::json& value,
                 const std::string& full, const std::string& source) {
  toml::array one;
  push_json(one, value, full, source);
  table.insert(key, std::move(*one.get(0)));
}

// A TOML value as JSON (the assignment's value, parsed as TOML).
nlohmann::json toml_to_json(const toml::node& node) {
  if (const auto* table = node.as_table()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto&& [key, value] : *table) out[std::string(key.str())] = toml_to_json(value);
    return out;
  }
  if (const auto* array = node.as_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& value : *array) out.push_back(toml_to_json(value));
    return out;
  }
  if (const auto* i = node.as_integer()) return i->get();
  if (const auto* f = node.as_floating_point()) return f->get();
  if (const auto* b = node.as_boolean()) return b->get();
  if (const auto* t = node.as_string()) return t->get();
  return node.value<std::string>().value_or("");  // dates and times, as text
}

// A value in TOML syntax; nullopt when it is not one.
std::optional<toml::table> parse_value(const std::string& text) {
  try {
    return toml::parse("value = " + text);
  } catch (const toml::parse_error&) {
    return std::nullopt;
  }
}

}  // namespace

void read_fields(const nlohmann::json& object, const FieldList& fields, const std::string& where,
                 const std::string& source) {
  if (!object.is_object())
    throw ScenarioError(fmt::format("{}: {} = {}: expected a table of key = value", source,
                                    where.empty() ? std::string("options") : where, object.dump()));
  toml::table table;
  for (const auto& [key, value] : object.items())
    insert_json(table, key, value, where.empty() ? key : where + "." + key, source);
  detail::apply_toml_fields(table, fields, where, detail::TomlDocument{source, {}});
}

nlohmann::json parse_assignment(std::string_view assignment, const std::string& source,
                                const FieldList* fields) {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string_view::npos || equals == 0)
    throw ScenarioError(fmt::format("{}: \"{}\": expected key=value", source, assignment));
  const std::string key(assignment.substr(0, equals));
  const std::string text(assignment.substr(equals + 1));
  std::vector<std::string> path;
  for (std::size_t start = 0; start <= key.size();) {
    const std::size_t dot = std::min(key.find('.', start), key.size());
    path.push_back(key.substr(start, dot - start));
    start = dot + 1;
  }
  // The dotted key down to the field it names, for the value's type (a list may lack brackets).
  const FieldList* list = fields;
  for (std::size_t k = 0; k + 1 < path.size() && list; ++k) {
    const FieldSection* section = list->section(path[k]);
    list = section ? section->fields.get() : nullptr;
  }
  const FieldSpec* spec = list ? list->field(path.back()) : nullptr;
  const bool is_list = spec && std::holds_alternative<std::vector<double>*>(spec->target);

  std::optional<toml::table> parsed = parse_value(text);
  if (!parsed && is_list && (text.empty() || text.front() != '['))
    parsed = parse_value("[" + text + "]");
  // { path[0]: { path[1]: ... value } }
  nlohmann::json nested = parsed ? toml_to_json(*parsed->get("value")) : nlohmann::json(text);
  for (std::size_t k = path.size(); k-- > 0;) nested = nlohmann::json{{path[k], std::move(nested)}};
  return nested;
}

void read_assignment(std::string_view assignment, const FieldList& fields, const std::string& where,
                     const std::string& source) {
  // Read as JSON input is, so that both give one message.
  read_fields(parse_assignment(assignment, source, &fields), fields, where, source);
}

nlohmann::json fields_to_json(const FieldList& fields) {
  nlohmann::json out = nlohmann::json::object();
  for (const FieldSpec& f : fields.fields())
    std::visit([&](auto* target) { out[f.key] = *target; }, f.target);
  for (const FieldSection& s : fields.sections()) out[s.key] = fields_to_json(*s.fields);
  return out;
}

namespace {

std::string type_text(const FieldSpec& f) {
  return std::visit(
      [&](auto* target) -> std::string {
        using T = std::remove_pointer_t<decltype(target)>;
        if constexpr (std::is_same_v<T, double>) return "real";
        if constexpr (std::is_same_v<T, std::int64_t> || std::is_same_v<T, int>) return "integer";
        if constexpr (std::is_same_v<T, std::size_t>) return "count";
        if constexpr (std::is_same_v<T, bool>) return "flag";
        if constexpr (std::is_same_v<T, std::string>) return "text";
        return "list of reals";
      },
      f.target);
}

std::string value_text(const FieldSpec& f) {
  return std::visit(
      [&](auto* target) -> std::string {
        using T = std::remove_pointer_t<decltype(target)>;
        if constexpr (std::is_same_v<T, bool>) return *target ? "true" : "false";
        if constexpr (std::is_same_v<T, std::string>) return "\"" + *target + "\"";
        if constexpr (std::is_same_v<T, std::vector<double>>)
          return fmt::format("[{}]", fmt::join(*target, ", "));
        return fmt::format("{}", *target);
      },
      f.target);
}

std::string range_text(const FieldSpec& f) {
  if (!f.choices.empty()) return fmt::format("{}", fmt::join(f.choices, ", "));
  if (std::holds_alternative<bool*>(f.target) || std::holds_alternative<std::string*>(f.target))
    return "";
  const bool integral = std::holds_alternative<int*>(f.target);
  const bool has_min =
      std::isfinite(f.min) && !(integral && f.min <= std::numeric_limits<int>::min());
  const bool has_max =
      std::isfinite(f.max) && !(integral && f.max >= std::numeric_limits<int>::max());
  if (has_min && has_max)
    return fmt::format("{}{}, {}]", f.min_exclusive ? "(" : "[", f.min, f.max);
  if (has_min) return fmt::format("{} {}", f.min_exclusive ? ">" : ">=", f.min);
  if (has_max) return fmt::format("<= {}", f.max);
  return "";
}

// A table cell: pipes escaped.
std::string cell_text(std::string text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string fields_markdown(const FieldList& fields, const std::string& where) {
  std::string out = "| key | type | default | range | meaning |\n|---|---|---|---|---|\n";
  for (const FieldSpec& f : fields.fields())
    out += fmt::format("| `{}` | {} | `{}` | {} | {} |\n", f.key, type_text(f),
                       cell_text(value_text(f)), cell_text(range_text(f)), cell_text(f.doc));
  for (const FieldSection& s : fields.sections()) {
    const std::string name = where.empty() ? s.key : where + "." + s.key;
    out += fmt::format("\n`{}`: {}\n\n", name, s.doc);
    out += fields_markdown(*s.fields, name);
  }
  return out;
}

}  // namespace ssmc
