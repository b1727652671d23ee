#include "ssmc/toml_limits.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ssmc {
namespace {

// A scan of TOML's lexical structure (TOML 1.0: keys, the four string kinds, arrays, inline
// tables, comments), just enough to count nesting. It accepts more than TOML does, so it never
// stops on valid input; where it does stop, the text is not TOML there and toml++ reports it.
// Its own recursion (one frame per array or inline table) ends at the limit.
class DepthScan {
 public:
  DepthScan(std::string_view text, std::string_view source) : t_(text), source_(source) {}

  void run() {
    if (t_.starts_with("\xEF\xBB\xBF")) i_ = 3;  // UTF-8 byte order mark
    std::size_t table_depth = 0;
    while (true) {
      skip_blank();
      if (at_end()) return;
      if (peek() == '#') {
        skip_comment();
        continue;
      }
      if (newline()) continue;
      if (peek() == '[') {
        ++i_;
        const bool array_of_tables = peek() == '[';
        if (array_of_tables) ++i_;
        std::size_t components = 0;
        if (!key(0, components)) return;
        skip_blank();
        if (!take(']') || (array_of_tables && !take(']'))) return;
        // [[a]] is an array whose elements are tables: one level more than [a]
        table_depth = components + (array_of_tables ? 1 : 0);
        check(table_depth);
      } else {
        std::size_t components = 0;
        if (!key(table_depth, components)) return;
        skip_blank();
        if (!take('=')) return;
        skip_blank();
        if (!value(table_depth + components)) return;
      }
      skip_blank();
      if (!at_end() && peek() == '#') skip_comment();
      if (!at_end() && !newline()) return;
    }
  }

 private:
  bool at_end() const { return i_ >= t_.size(); }
  char peek(std::size_t ahead = 0) const { return i_ + ahead < t_.size() ? t_[i_ + ahead] : '\0'; }
  bool take(char c) {
    if (at_end() || t_[i_] != c) return false;
    ++i_;
    return true;
  }
  void skip_blank() {
    while (!at_end() && (t_[i_] == ' ' || t_[i_] == '\t')) ++i_;
  }
  void skip_comment() {
    while (!at_end() && t_[i_] != '\n' && t_[i_] != '\r') ++i_;
  }
  bool newline() {
    if (peek() == '\n') {
      ++i_;
    } else if (peek() == '\r' && peek(1) == '\n') {
      i_ += 2;
    } else {
      return false;
    }
    ++line_;
    return true;
  }
  // Blanks, comments and line breaks, as allowed between the elements of an array.
  void skip_space() {
    while (true) {
      skip_blank();
      if (peek() == '#') skip_comment();
      if (!newline()) return;
    }
  }

  void check(std::size_t depth) const {
    if (depth > toml_max_depth)
      throw std::invalid_argument(fmt::format(
          "{}: line {}: TOML nested more than {} levels deep (table header and dotted key "
          "components, arrays and inline tables count together); the limit is {}",
          source_, line_, toml_max_depth, toml_max_depth));
  }

  static bool bare_key_char(char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || static_cast<unsigned char>(c) >= 0x80;
  }

  // A dotted key whose first component sits at depth `base` + 1; counts its components and
  // checks the depth as it goes, so a key of 50 000 components stops at the 65th level.
  bool key(std::size_t base, std::size_t& components) {
    components = 0;
    while (true) {
      skip_blank();
      if (peek() == '"' || peek() == '\'') {
        if (!string()) return false;
      } else {
        const std::size_t begin = i_;
        while (!at_end() && bare_key_char(t_[i_])) ++i_;
        if (i_ == begin) return false;
      }
      ++components;
      check(base + components);
      skip_blank();
      if (!take('.')) return true;
    }
  }

  // Any of the four string kinds, from its opening quote.
  bool string() {
    const char quote = t_[i_];
    const bool escapes = quote == '"';
    const std::string triple(3, quote);
    if (t_.substr(i_, 3) == triple) {
      i_ += 3;
      while (!at_end()) {
        if (escapes && t_[i_] == '\\') {
          if (peek(1) == '\n') ++line_;
          i_ += 2;
          continue;
        }
        if (t_.substr(i_, 3) == triple) {
          i_ += 3;
          for (int extra = 0; extra < 2 && peek() == quote; ++extra) ++i_;  // """a"""" is a"
          return true;
        }
        if (t_[i_] == '\n') ++line_;
        ++i_;
      }
      return false;
    }
    ++i_;
    while (!at_end() && t_[i_] != '\n') {
      if (escapes && t_[i_] == '\\') {
        i_ += 2;
        continue;
      }
      if (t_[i_++] == quote) return true;
    }
    return false;
  }

  // The value at nesting level `depth` (already checked).
  bool value(std::size_t depth) {
    const char c = peek();
    if (c == '"' || c == '\'') return string();
    if (c == '[') {
      ++i_;
      while (true) {
        skip_space();
        if (take(']')) return true;
        check(depth + 1);
        if (!value(depth + 1)) return false;
        skip_space();
        if (take(']')) return true;
        if (!take(',')) return false;
      }
    }
    if (c == '{') {
      ++i_;
      while (true) {
        skip_space();
        if (take('}')) return true;
        std::size_t components = 0;
        if (!key(depth, components)) return false;
        skip_blank();
        if (!take('=')) return false;
        skip_blank();
        if (!value(depth + components)) return false;
        skip_space();
        if (take('}')) return true;
        if (!take(',')) return false;
      }
    }
    // A number, boolean or date-time ("1979-05-27 07:32:00Z" holds a blank): up to a delimiter.
    const std::size_t begin = i_;
    while (!at_end()) {
      const char d = t_[i_];
      if (d == ',' || d == '[' || d == ']' || d == '{' || d == '}' || d == '#' || d == '\n' ||
          d == '\r' || d == '"' || d == '\'')
        break;
      ++i_;
    }
    return i_ > begin;
  }

  std::string_view t_;
  std::string_view source_;
  std::size_t i_ = 0;
  std::size_t line_ = 1;
};

}  // namespace

void check_toml_limits(std::string_view text, std::string_view source) {
  if (text.size() > toml_max_bytes)
    throw std::invalid_argument(fmt::format("{}: {} bytes of TOML; the limit is 16 MiB ({} bytes)",
                                            source, text.size(), toml_max_bytes));
  DepthScan(text, source).run();
}

std::string shown_in_message(std::string_view text) {
  constexpr std::size_t whole = 64, kept = 60;
  if (text.size() <= whole) return std::string(text);
  return std::string(text.substr(0, kept)) + "... (" + std::to_string(text.size()) + " characters)";
}

std::string key_in_message(std::string_view key) {
  auto plain = [](unsigned char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  };
  if (!key.empty() && std::all_of(key.begin(), key.end(), plain)) return shown_in_message(key);
  std::string quoted = "\"";
  for (const unsigned char c : key) {
    if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += static_cast<char>(c);
    } else if (c == '\n') {
      quoted += "\\n";
    } else if (c < 0x20 || c == 0x7f) {
      quoted += fmt::format("\\u{:04x}", c);
    } else {
      quoted += static_cast<char>(c);
    }
  }
  return shown_in_message(quoted + '"');
}

}  // namespace ssmc
