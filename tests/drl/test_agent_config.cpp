#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "ssmc/drl/agent_config.hpp"

#include <catch2/catch.hpp>

using namespace ssmc::drl;
using Catch::Matchers::Contains;

namespace {

// The agent configuration of a PPO run written by ssmc-drl before the per-algorithm sections
// (`train --algo ppo --seed 3 --set rollout_steps=200 --set ppo_epochs=2`): format 1, every field
// at the top level.
nlohmann::json format1_record() {
  std::ifstream in(std::string(SSMC_TEST_DATA_DIR) + "/agent_config_format1.json");
  REQUIRE(in.good());
  return nlohmann::json::parse(in);
}

// The value at a dotted key ("td3.policy_delay").
const nlohmann::json& at_dotted(const nlohmann::json& json, const std::string& key) {
  const auto dot = key.find('.');
  if (dot == std::string::npos) return json.at(key);
  return json.at(key.substr(0, dot)).at(key.substr(dot + 1));
}

}  // namespace

TEST_CASE("each algorithm's parameters are a section of the agent", "[drl][agent_config]") {
  AgentConfig c;
  apply_override(c, "td3.policy_delay=3");
  apply_override(c, "ppo.clip=0.1");
  apply_override(c, "bandit.arms=0.2,0.8");
  set_parameter(c, "transsac.window", "6");
  CHECK(c.td3.policy_delay == 3);
  CHECK(c.ppo.clip == 0.1);
  CHECK(c.bandit.arms == std::vector<double>{0.2, 0.8});
  CHECK(c.transsac.window == 6);

  const nlohmann::json json = config_to_json(c);
  CHECK(json.at("format") == kAgentConfigFormat);
  CHECK(json.at("td3").at("policy_delay") == 3);
  CHECK(json.at("ppo").at("clip") == 0.1);
  CHECK_FALSE(json.contains("policy_delay"));
  const AgentConfig back = config_from_json(json);
  CHECK(config_to_json(back) == json);

  SECTION("a field's rule names its section") {
    CHECK_THROWS_WITH(apply_override(c, "td3.policy_delay=0"),
                      "--set: agent.td3.policy_delay = 0: must be >= 1");
    AgentConfig odd;
    odd.transsac.model_dim = 30;
    odd.transsac.heads = 4;
    CHECK_THROWS_WITH(odd.validate(), Contains("agent.transsac.model_dim = 30") &&
                                          Contains("multiple of agent.transsac.heads = 4"));
  }
  SECTION("a key of the flat layout is refused with its new name") {
    CHECK_THROWS_WITH(apply_override(c, "policy_delay=3"),
                      "--set: agent.policy_delay: renamed agent.td3.policy_delay (options by "
                      "algorithm)");
    CHECK_THROWS_WITH(set_parameter(c, "ppo_epochs", "2"),
                      Contains("agent.ppo_epochs: renamed agent.ppo.epochs"));
    CHECK(legacy_agent_key("mab_epsilon") == "bandit.epsilon");
    CHECK(legacy_agent_key("batch_size").empty());
  }
}

TEST_CASE("a format-1 configuration loads with every value at its new key", "[drl][agent_config]") {
  const nlohmann::json old = format1_record();
  REQUIRE_FALSE(old.contains("format"));
  const AgentConfig c = config_from_json(old);
  CHECK(c.algorithm == "ppo");
  CHECK(c.ppo.rollout_steps == 200);
  CHECK(c.ppo.epochs == 2);
  const nlohmann::json now = config_to_json(c);
  // Every field of the old record, renamed or not, holds the same value, and nothing else is
  // there but the sections and the format.
  std::size_t fields = 0;
  for (auto it = old.begin(); it != old.end(); ++it) {
    const std::string renamed = legacy_agent_key(it.key());
    INFO(it.key());
    CHECK(at_dotted(now, renamed.empty() ? it.key() : renamed) == it.value());
    ++fields;
  }
  std::size_t now_fields = 0;
  for (auto it = now.begin(); it != now.end(); ++it)
    now_fields += it.value().is_object() ? it.value().size() : (it.key() == "format" ? 0 : 1);
  CHECK(now_fields == fields);
}

TEST_CASE("a configuration of a later format is refused naming it", "[drl][agent_config]") {
  nlohmann::json json = config_to_json(AgentConfig{});
  json["format"] = kAgentConfigFormat + 1;
  CHECK_THROWS_WITH(config_from_json(json), Contains("format 3: this build reads formats 1 to 2"));
  json["format"] = "2";
  CHECK_THROWS_WITH(config_from_json(json), Contains("format = \"2\": expected an integer"));
}
