// The nesting and size limits checked before toml++ parses (ssmc/toml_limits.hpp): without them a
// table header of 50 000 components overflows toml++'s stack.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "ssmc/scenario.hpp"
#include "ssmc/toml_limits.hpp"

namespace {

std::string repeat(const std::string& part, std::size_t n, const std::string& separator = "") {
  std::string out;
  for (std::size_t k = 0; k < n; ++k) out += (k ? separator : "") + part;
  return out;
}

std::string refusal(const std::string& text) {
  try {
    ssmc::check_toml_limits(text, "deep.toml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST_CASE("a scenario nested 50 000 levels deep is refused with the line and the limit", "[toml]") {
  const std::string header = "[" + repeat("a", 50000, ".") + "]\n";
  const std::string dotted_key = "# a comment\n\n" + repeat("a", 50000, ".") + " = 1\n";
  const std::string arrays = "x = " + repeat("[", 50000) + repeat("]", 50000) + "\n";
  const std::string inline_tables = "x = " + repeat("{a = ", 50000) + "1" + repeat("}", 50000);
  const std::string arrays_of_tables = "[[" + repeat("a", 50000, ".") + "]]\n";
  for (const auto& [what, text, line] :
       {std::tuple{"table header", header, 1}, std::tuple{"dotted key", dotted_key, 3},
        std::tuple{"arrays", arrays, 1}, std::tuple{"inline tables", inline_tables, 1},
        std::tuple{"array of tables", arrays_of_tables, 1}}) {
    INFO(what);
    CHECK_THROWS_WITH(ssmc::parse_scenario(text, "deep.toml"),
                      Catch::StartsWith("deep.toml: line " + std::to_string(line) + ": ") &&
                          Catch::Contains("more than 64 levels deep") &&
                          Catch::Contains("the limit is 64"));
  }
}

TEST_CASE("64 levels pass, 65 do not, counted over headers, dotted keys and values together",
          "[toml]") {
  CHECK(refusal("[" + repeat("a", 64, ".") + "]\n") == "accepted");
  CHECK_THAT(refusal("[" + repeat("a", 65, ".") + "]\n"), Catch::Contains("line 1"));
  CHECK(refusal(repeat("a", 64, ".") + " = 1\n") == "accepted");
  CHECK(refusal(repeat("a", 65, ".") + " = 1\n") != "accepted");
  // [a.b] then c.d = [[1]]: a, b, c, d, the two arrays: 6 levels
  CHECK(refusal("[" + repeat("t", 60, ".") + "]\nc.d = [[1]]\n") == "accepted");
  CHECK_THAT(refusal("[" + repeat("t", 61, ".") + "]\n\nc.d = [[1]]\n"), Catch::Contains("line 3"));
  CHECK(refusal("x = " + repeat("[", 64) + repeat("]", 64)) == "accepted");
  CHECK(refusal("x = " + repeat("[", 65) + repeat("]", 65)) != "accepted");
  // a later header starts from its own depth again
  CHECK(refusal("[" + repeat("a", 60, ".") + "]\n[b]\n" + repeat("k", 60, ".") + " = 1\n") ==
        "accepted");
}

TEST_CASE("brackets and dots inside strings and comments do not count", "[toml]") {
  const std::string deep = repeat("[", 1000) + repeat(".", 1000);
  CHECK(refusal("a = \"" + deep + "\"\n") == "accepted");
  CHECK(refusal("a = '" + deep + "'\n") == "accepted");
  CHECK(refusal("a = \"\"\"\n" + deep + "\n[x]\n\"\"\"\n") == "accepted");
  CHECK(refusal("a = '''\n" + deep + "\n'''\nb = 2\n") == "accepted");
  CHECK(refusal("a = \"\\\"" + deep + "\"\n") == "accepted");  // an escaped quote
  CHECK(refusal("# " + deep + "\na = 1 # " + deep + "\n") == "accepted");
  CHECK(refusal("\"" + repeat("a.", 100) + "\" = 1\n") == "accepted");  // one quoted key
  CHECK(refusal("d = 1979-05-27 07:32:00Z\nx = [1, 2, # c\n  3]\n") == "accepted");
  // and a quoted string after the strings still counts
  CHECK(refusal("a = \"[[\"\nx = " + repeat("[", 70) + repeat("]", 70) + "\n") != "accepted");
}

TEST_CASE("TOML over 16 MiB is refused by its size", "[toml]") {
  const std::string big = "a = \"" + std::string(ssmc::toml_max_bytes, 'x') + "\"\n";
  CHECK_THAT(refusal(big), Catch::Contains("bytes of TOML; the limit is 16 MiB"));
  CHECK(refusal(std::string(1000, '\n')) == "accepted");
}

TEST_CASE("every scenario and study file ssmc ships passes the limits", "[toml]") {
  CHECK(refusal(ssmc::to_toml(ssmc::default_scenario(), true)) == "accepted");
  std::size_t files = 0;
  const auto studies = std::filesystem::path(SSMC_SOURCE_DIR) / "experiments" / "studies";
  for (const auto& entry : std::filesystem::recursive_directory_iterator(studies)) {
    if (entry.path().extension() != ".toml") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    INFO(entry.path());
    CHECK(refusal(text.str()) == "accepted");
    ++files;
  }
  CHECK(files > 0);
}

TEST_CASE("a huge unknown key is named in a short line", "[toml][scenario]") {
  const std::string key(5 << 20, 'k');
  std::string message;
  try {
    ssmc::parse_scenario("[radio]\n" + key + " = 1\n");
  } catch (const std::exception& e) {
    message = e.what();
  }
  CHECK(message.size() < 400);
  CHECK_THAT(message, Catch::Contains("radio.kkkk"));
  CHECK_THAT(message, Catch::Contains("(5242886 characters)"));  // "radio." and the key
  CHECK_THAT(message, Catch::Contains("unknown key"));
  CHECK(ssmc::shown_in_message("short") == "short");
}
