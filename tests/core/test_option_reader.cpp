// The one option reader (ssmc/option_reader.hpp): JSON and key=value text reach a declared
// options type through the same rules and give the same one-line errors as a scenario file.
#include <catch2/catch.hpp>
#include <string>

#include "ssmc/option_reader.hpp"
#include "ssmc/scenario.hpp"

namespace {

struct Inner {
  double rate = 0.5;
  void describe(ssmc::FieldList& f) { f.real("rate", rate, "a share", 0.0, 1.0); }
};

struct Options {
  double scale = 1.0;
  std::size_t count = 3;
  int iterations = 10;
  bool flag = false;
  std::string name = "sac";
  std::vector<double> weights;
  Inner inner;
  void describe(ssmc::FieldList& f) {
    f.positive("scale", scale, "a scale");
    f.count("count", count, "a count", 1);
    f.integer("iterations", iterations, "an int", 1);
    f.flag("flag", flag, "a flag");
    f.text("name", name, "a name", {"sac", "td3"});
    f.reals("weights", weights, "weights", 0.0, 1.0);
    f.section("inner", inner, "inner table");
  }
};

std::string json_error(const nlohmann::json& json) {
  Options o;
  ssmc::FieldList f;
  o.describe(f);
  try {
    ssmc::read_fields(json, f, "opt", "src");
  } catch (const ssmc::ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string text_error(const std::string& assignment) {
  Options o;
  ssmc::FieldList f;
  o.describe(f);
  try {
    ssmc::read_assignment(assignment, f, "opt", "src");
  } catch (const ssmc::ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("key=value and JSON set every kind of field, sections included", "[options]") {
  Options o;
  ssmc::FieldList f;
  o.describe(f);
  ssmc::read_assignment("scale=2.5", f, "opt", "src");
  ssmc::read_assignment("count=7", f, "opt", "src");
  ssmc::read_assignment("iterations=300", f, "opt", "src");
  ssmc::read_assignment("flag=true", f, "opt", "src");
  ssmc::read_assignment("name=td3", f, "opt", "src");         // a bare word is text
  ssmc::read_assignment("weights=0.3,0.7", f, "opt", "src");  // brackets may be left out
  ssmc::read_assignment("inner.rate=0.25", f, "opt", "src");
  CHECK(o.scale == 2.5);
  CHECK(o.count == 7);
  CHECK(o.iterations == 300);
  CHECK(o.flag);
  CHECK(o.name == "td3");
  CHECK(o.weights == std::vector<double>{0.3, 0.7});
  CHECK(o.inner.rate == 0.25);
  ssmc::read_assignment("weights=", f, "opt", "src");
  CHECK(o.weights.empty());

  // What fields_to_json writes, read_fields reads back.
  const nlohmann::json written = ssmc::fields_to_json(f);
  CHECK(written["inner"]["rate"] == 0.25);
  Options back;
  ssmc::FieldList g;
  back.describe(g);
  ssmc::read_fields(written, g, "opt", "src");
  CHECK(ssmc::fields_to_json(g) == written);
}

TEST_CASE("JSON and key=value give the same one-line errors, naming key, value and rule",
          "[options]") {
  // A count never wraps: -1 is refused before it becomes 2^64 - 1.
  CHECK(json_error({{"count", -1}}) == "src: opt.count = -1: must be >= 1");
  CHECK(text_error("count=-1") == json_error({{"count", -1}}));
  CHECK(text_error("iterations=3000000000") ==
        "src: opt.iterations = 3000000000: must lie in [1, 2147483647]");
  CHECK(json_error({{"scale", 0}}) == "src: opt.scale = 0: must be > 0");
  CHECK(text_error("scale=0") == json_error({{"scale", 0}}));
  CHECK(json_error({{"count", 2.5}}) ==
        "src: opt.count = 2.5: expected an integer (a whole number), got a fraction");
  CHECK(text_error("count=abc") == "src: opt.count: expected an integer, got a string");
  CHECK(json_error({{"count", "abc"}}) == text_error("count=abc"));
  CHECK(json_error({{"name", "ppo"}}) == "src: opt.name = \"ppo\": must be one of sac, td3");
  CHECK(json_error({{"inner", {{"rate", 2}}}}) == "src: opt.inner.rate = 2: must lie in [0, 1]");
  CHECK(text_error("inner.rate=2") == json_error({{"inner", {{"rate", 2}}}}));
  CHECK(json_error({{"inner", 3}}) == "src: opt.inner: expected a table, got an integer");
  const std::string unknown = text_error("cuont=3");
  CHECK(unknown == json_error({{"cuont", 3}}));
  CHECK_THAT(unknown, Catch::StartsWith("src: opt.cuont: unknown key; known keys of [opt] are "
                                        "scale, count, iterations, flag, name, weights, inner"));
  CHECK(text_error("count") == "src: \"count\": expected key=value");
  CHECK(json_error({{"flag", nullptr}}) == "src: opt.flag = null: not a value");
}

TEST_CASE("a scenario file and the reader share their messages", "[options]") {
  // The scenario's TOML reader is the same function: its wrong-type message has the same form.
  try {
    ssmc::parse_scenario("[radio]\nnoise_dbm = \"x\"\n", "s.toml");
    FAIL("no error");
  } catch (const ssmc::ScenarioError& e) {
    CHECK_THAT(std::string(e.what()),
               Catch::StartsWith("s.toml: radio.noise_dbm (line 2): expected a number, got a "
                                 "string"));
  }
}
