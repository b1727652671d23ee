#pragma once
// What the ssmc program refuses before any subcommand runs, for every area's subcommands at once
// (they register their options in their own files; these checks are added after all have):
//   - an unsigned integer option given a negative value: CLI11 reads "-1" with strtoull, which
//     wraps it to 18446744073709551615 (`--seed -1`, `--jobs -1` would start one worker per cell);
//   - an integer option given a value outside 64 bits: strtoull/strtoll saturate silently;
//   - a number option given an empty value: CLI11 reads it as 0 (`--seed ''`, `--weight ''`);
//   - a real-valued option given nan or inf, which passes every range check;
//   - an empty path (--out, --db, --scenario, --checkpoint, ...): an empty --out writes nowhere;
//   - a directory given to an option that reads a file (--scenario, --db, --study and positional
//     FILE arguments): reading it would yield an empty file, i.e. the defaults;
//   - a word that names no subcommand where a subcommand is required: CLI11 says only "A
//     subcommand is required".
// Each refusal is one line naming the option (or word) and the value.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace ssmc::cli {

// Adds the option checks to every option of `app` and of all its subcommands, recursively.
void add_value_checks(CLI::App& app);

// The error for the first word of argv[1..argc) that names no subcommand where `app` (or the
// subcommand reached so far) requires one, e.g. "unknown subcommand 'simulat' of ssmc; expected
// one of: scenario, simulate, ..."; empty when there is none. Stops at the first option (a word
// starting with '-'), since after it words may be values.
std::optional<std::string> unknown_subcommand(const CLI::App& app, int argc,
                                              const char* const* argv);

}  // namespace ssmc::cli
