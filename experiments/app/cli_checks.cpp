#include "cli_checks.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

namespace ssmc::cli {
namespace {

// CLI11 names an option's value type "UINT", "INT", "FLOAT", ... followed by ":..." for each
// validator with a description.
bool type_is(const CLI::Option& option, std::string_view type) {
  const std::string name = option.get_type_name();
  return name == type || name.starts_with(std::string(type) + ":");
}

// The same conversion as CLI11's (base 0: decimal, 0x hexadecimal, leading 0 octal), to see the
// overflow that strtoull/strtoll report only through errno.
bool out_of_range(const std::string& value, bool is_unsigned) {
  errno = 0;
  char* end = nullptr;
  if (is_unsigned)
    std::strtoull(value.c_str(), &end, 0);
  else
    std::strtoll(value.c_str(), &end, 0);
  return errno == ERANGE;
}

// CLI11 reads an empty value of a number option as 0 (`--seed ''` would run seed 0), so an empty
// or blank value is refused by every number option, whatever its type.
bool blank(const std::string& value) {
  return value.find_first_not_of(" \t") == std::string::npos;
}

std::string blank_message(const std::string& value, std::string_view expected) {
  return fmt::format("'{}' is empty; {} is expected (leave the option out for its default)", value,
                     expected);
}

CLI::Validator unsigned_value() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        if (blank(value)) return blank_message(value, "a whole number >= 0");
        const auto first = value.find_first_not_of(" \t");
        if (first != std::string::npos && value[first] == '-')
          return fmt::format("{} is negative; it must be a whole number >= 0", value);
        if (out_of_range(value, true))
          return fmt::format("{} is out of range; it must be at most 18446744073709551615", value);
        return {};
      },
      "");
}

CLI::Validator signed_value() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        if (blank(value)) return blank_message(value, "a whole number");
        if (out_of_range(value, false))
          return fmt::format(
              "{} is out of range; it must lie in -9223372036854775808..9223372036854775807",
              value);
        return {};
      },
      "");
}

// A real-valued option given nan or inf (or a number beyond double, which strtod makes inf): no
// option of ssmc means a weight, probability, offset or reference point that is not finite, and
// nan passes every range check (`--report-weight nan` would print nan and exit 0).
CLI::Validator finite_value() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        if (blank(value)) return blank_message(value, "a finite number");
        char* end = nullptr;
        const double x = std::strtod(value.c_str(), &end);
        if (end != value.c_str() && !std::isfinite(x))
          return fmt::format("{} is not a finite number", value);
        return {};
      },
      "");
}

// A path option given an empty value: an empty --out would write into the working folder or
// nowhere (`ssmc train --out ''` trained and wrote nothing), an empty --scenario would read as the
// default scenario.
CLI::Validator non_empty_path() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        if (value.empty())
          return "'' is empty; a path is expected (leave the option out for its default)";
        return {};
      },
      "");
}

CLI::Validator not_a_directory() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        std::error_code ec;
        if (std::filesystem::is_directory(value, ec))
          return fmt::format("{} is a directory; a file is expected", value);
        return {};
      },
      "");
}

bool reads_a_file(const CLI::Option& option) {
  static const std::set<std::string> names{"--scenario", "--db", "--study",
                                           "FILE",       "file", "files"};
  return names.count(option.get_name()) != 0 || names.count(option.get_name(true)) != 0;
}

bool takes_a_path(const CLI::Option& option) {
  static const std::set<std::string> names{"--out", "--clairvoyant-out", "--checkpoint"};
  return reads_a_file(option) || names.count(option.get_name()) != 0;
}

}  // namespace

void add_value_checks(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    if (option->get_expected_max() == 0) continue;  // a flag
    if (type_is(*option, "UINT"))
      option->check(unsigned_value());
    else if (type_is(*option, "INT"))
      option->check(signed_value());
    else if (type_is(*option, "FLOAT"))
      option->check(finite_value());
    if (takes_a_path(*option)) option->check(non_empty_path());
    if (reads_a_file(*option)) option->check(not_a_directory());
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) add_value_checks(*sub);
}

std::optional<std::string> unknown_subcommand(const CLI::App& app, int argc,
                                              const char* const* argv) {
  const CLI::App* current = &app;
  std::string path = app.get_name().empty() ? "ssmc" : app.get_name();
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word.front() == '-') return std::nullopt;
    const auto subcommands = current->get_subcommands([](const CLI::App*) { return true; });
    const CLI::App* next = nullptr;
    for (const CLI::App* sub : subcommands)
      if (sub->check_name(word)) next = sub;
    if (next) {
      current = next;
      path += " " + next->get_name();
      continue;
    }
    const bool takes_positionals =
        !current->get_options([](const CLI::Option* o) { return o->get_positional(); }).empty();
    if (current->get_require_subcommand_min() == 0 || takes_positionals || subcommands.empty())
      return std::nullopt;
    std::string names;
    for (const CLI::App* sub : subcommands) names += (names.empty() ? "" : ", ") + sub->get_name();
    return fmt::format("unknown subcommand '{}' of {}; expected one of: {}", word, path, names);
  }
  return std::nullopt;
}

}  // namespace ssmc::cli
