#pragma once
// Limits on TOML input, checked before toml++ sees it. toml++ builds one nested table per
// component of a table header or dotted key, recursively, and nests arrays and inline tables
// recursively too, so `[a.a.a...]` with 50 000 components overflows the stack (SIGSEGV) instead of
// failing with an error. Nothing ssmc reads (scenarios, studies, agent tables) nests deeper than
// a handful of levels.
#include <cstddef>
#include <string>
#include <string_view>

namespace ssmc {

// Levels of nesting: the components of the enclosing table header, plus those of the dotted key,
// plus one per array or inline table the value sits in. `[a.b]` then `c.d = [[1]]` reaches 6.
inline constexpr std::size_t toml_max_depth = 64;
inline constexpr std::size_t toml_max_bytes = std::size_t{16} << 20;  // 16 MiB

// Throws std::invalid_argument "SOURCE: line L: ... nested more than 64 levels deep ..." or
// "SOURCE: N bytes of TOML; the limit is 16 MiB". Text that is not valid TOML is left to toml++
// to report: the scan stops where it stops understanding the text, and toml++ stops there too.
void check_toml_limits(std::string_view text, std::string_view source);

// The same, returning `text`, so a parse call can check its input in place:
// toml::parse(checked_toml(text, source), source).
inline std::string_view checked_toml(std::string_view text, std::string_view source) {
  check_toml_limits(text, source);
  return text;
}

// A key or value as an error message shows it: whole up to 64 characters, else its first 60 and
// how long it is ("aaaa... (5242880 characters)"), so a huge unknown key gives one short line.
std::string shown_in_message(std::string_view text);
// A key as a message shows it: as written where it holds only letters, digits, '_', '-' and '.';
// else quoted, with quotes, backslashes and control characters escaped, so that a hostile key
// ("time.slot_count = 3\n#") reads as one key on one line. Shortened as shown_in_message.
std::string key_in_message(std::string_view key);

}  // namespace ssmc
