#pragma once
// The TOML side of the one option reader (ssmc/option_reader.hpp): a TOML table applied onto a
// FieldList. The JSON and key=value readers turn their input into a TOML table and come here, so
// every options type — scenario sections, agent, offline solver — gives the same messages.
#include <toml++/toml.h>

#include <cstdint>
#include <string>
#include <string_view>

#include "ssmc/parameter_table.hpp"

namespace ssmc::detail {

// 2^53: every integer up to this magnitude has an exact double, the next one (2^53 + 1) has not.
constexpr std::int64_t kExactIntegerLimit = std::int64_t{1} << 53;

// The text being read: its name for messages and the text itself, so that a message can quote a
// value as written ("1e30", not the -9223372036854775808 it would have become). `text` is empty
// for input that has no text of its own (JSON, a value built in code): values are then shown as
// parsed.
struct TomlDocument {
  std::string name;
  std::string_view text;

  // The source text of a value node (one line), or "" when its position is unknown.
  std::string written(const toml::node& n) const;
  // "key = value (line L)" with the value as written, for messages about one value.
  std::string quote(const std::string& key, const toml::node& n, double parsed) const;
};

// " (line L)", or "" for a node without a position.
std::string toml_line_of(const toml::node& n);
// "a table", "an integer", ...
std::string toml_type_name(const toml::node& n);

// Applies `table` onto `fields` (sections as sub-tables): unknown keys and wrong types are refused,
// then every range is checked. Throws ScenarioError "<doc.name>: <where>.<key>...: <rule>".
void apply_toml_fields(const toml::table& table, const FieldList& fields, const std::string& where,
                       const TomlDocument& doc);

}  // namespace ssmc::detail
