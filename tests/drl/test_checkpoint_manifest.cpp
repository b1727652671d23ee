// The manifest checks of the checkpoint loader (checkpoint_manifest.hpp). Regressions of inputs the
// fuzz target tests/fuzz/fuzz_checkpoint_manifest.cpp found: a value of the wrong type escaped as
// nlohmann's own exception naming neither checkpoint nor key, and "files" entries could name
// paths outside the checkpoint folder.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>

#include "ssmc/drl/checkpoint_manifest.hpp"

using ssmc::drl::parse_checkpoint_manifest;

namespace {

constexpr const char* valid =
    R"({"format": "ssmc-drl-checkpoint", "version": 2, "algorithm": "sac", "files": {)"
    R"("tensors.pt": {"size": 12, "fnv1a64": "cbf29ce484222325"}}})";

std::string with(const std::string& key, const std::string& json_value) {
  std::string text = R"({"format": "ssmc-drl-checkpoint", "version": 2, "algorithm": "sac", )"
                     R"("files": {"tensors.pt": {"size": 12, "fnv1a64": "cbf29ce484222325"}}, )";
  return text + "\"" + key + "\": " + json_value + "}";
}

}  // namespace

TEST_CASE("a checkpoint manifest that names its files properly is accepted", "[drl][checkpoint]") {
  const nlohmann::json manifest = parse_checkpoint_manifest(valid, "ck");
  CHECK(manifest.at("algorithm") == "sac");
  CHECK(manifest.at("files").at("tensors.pt").at("size") == 12);
}

TEST_CASE("a checkpoint manifest value of the wrong type is refused naming the key",
          "[drl][checkpoint]") {
  // nlohmann::json duplicate keys: the last one wins, so `with` overrides the valid value.
  CHECK_THROWS_WITH(parse_checkpoint_manifest(with("format", "1"), "ck"),
                    Catch::Contains("ck is not an ssmc deep-RL checkpoint"));
  CHECK_THROWS_WITH(parse_checkpoint_manifest(with("version", "\"2\""), "ck"),
                    Catch::Contains("has version \"2\", this build reads 2"));
  CHECK_THROWS_WITH(parse_checkpoint_manifest(with("version", "2.0"), "ck"),
                    Catch::Contains("has version 2.0"));
  CHECK_THROWS_WITH(parse_checkpoint_manifest(with("algorithm", "7"), "ck"),
                    Catch::Contains("manifest algorithm = 7 is not the name of an algorithm"));
  CHECK_THROWS_WITH(parse_checkpoint_manifest(with("files", "[1, 2]"), "ck"),
                    Catch::Contains("manifest files = [1,2] is not an object"));
  CHECK_THROWS_WITH(
      parse_checkpoint_manifest(with("files", R"({"tensors.pt": {"size": -1, "fnv1a64": "x"}})"),
                                "ck"),
      Catch::Contains(R"(manifest files["tensors.pt"] = {"fnv1a64":"x","size":-1} must be)"));
  CHECK_THROWS_WITH(
      parse_checkpoint_manifest(with("files", R"({"tensors.pt": {"size": 1.5e3}})"), "ck"),
      Catch::Contains("must be {\"size\": bytes, \"fnv1a64\": 16 hex digits}"));
  CHECK_THROWS_WITH(parse_checkpoint_manifest(with("files", "{}"), "ck"),
                    Catch::Contains("manifest files lists no tensors.pt"));
  CHECK_THROWS_AS(parse_checkpoint_manifest("[]", "ck"), std::invalid_argument);
  CHECK_THROWS_WITH(parse_checkpoint_manifest("{\"format\": ", "ck"),
                    Catch::Contains("manifest.json is corrupt"));
}

TEST_CASE("a checkpoint manifest may name only files inside the checkpoint folder",
          "[drl][checkpoint]") {
  for (const std::string name : {"../tensors.pt", "/etc/passwd", "a/b.bin", "..", ".", ""}) {
    const std::string files = "{\"" + name + R"(": {"size": 1, "fnv1a64": "cbf29ce484222325"}, )" +
                              R"("tensors.pt": {"size": 1, "fnv1a64": "cbf29ce484222325"}})";
    CAPTURE(name);
    CHECK_THROWS_WITH(parse_checkpoint_manifest(with("files", files), "ck"),
                      Catch::Contains("which is not a file inside the checkpoint folder"));
  }
}
