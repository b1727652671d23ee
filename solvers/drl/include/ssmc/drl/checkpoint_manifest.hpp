#pragma once
// The manifest.json of a deep-RL checkpoint (checkpoint.hpp), read and checked without LibTorch,
// so that its checks can be tested and fuzzed on their own
// (tests/fuzz/fuzz_checkpoint_manifest.cpp).
#include <filesystem>
#include <string_view>

#include <nlohmann/json.hpp>

namespace ssmc::drl {

inline constexpr const char* checkpoint_format = "ssmc-drl-checkpoint";
// 2: SAC, TransSAC, DDPG and TD3 optimisers hold one flat tensor per network set
// (flat_parameters.hpp).
inline constexpr int checkpoint_version = 2;

// Parses the text of `dir`/manifest.json and checks what CheckpointReader relies on: format,
// version (an integer), algorithm (a non-empty string) and files, an object whose keys are plain
// file names inside `dir` (no '/', '.' or '..'), each {"size": unsigned integer, "fnv1a64": 16 hex
// digits}, tensors.pt among them. Throws std::invalid_argument naming `dir`, the key, its value and
// the rule.
nlohmann::json parse_checkpoint_manifest(std::string_view text, const std::filesystem::path& dir);

}  // namespace ssmc::drl
