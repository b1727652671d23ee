// libFuzzer target: the JSON/manifest part of the deep-RL checkpoint loader
// (solvers/drl/src/checkpoint_manifest.cpp), which needs no LibTorch; the tensor archive itself is
// LibTorch's format and LibTorch's reader, not fuzzed here. Contract: parse_checkpoint_manifest
// returns a manifest or throws std::invalid_argument naming the checkpoint and the rule; anything
// else is a bug. An accepted manifest must also bear the uses CheckpointReader makes of it
// (checkpoint.cpp): algorithm() as a string, "files" an object, and for every entry its name a
// plain file name inside the checkpoint folder, its "size" as an unsigned integer and its "fnv1a64"
// as a string.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include "ssmc/drl/checkpoint_manifest.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  nlohmann::json manifest;
  try {
    manifest = ssmc::drl::parse_checkpoint_manifest(text, "fuzz-checkpoint");
  } catch (const std::invalid_argument&) {
    return 0;  // refused with the documented error
  }
  (void)manifest.at("algorithm").get<std::string>();
  if (!manifest.at("files").is_object()) {
    std::fprintf(stderr, "manifest \"files\" is not an object\n");
    std::abort();
  }
  for (const auto& [file, info] : manifest.at("files").items()) {
    if (file.empty() || file == "." || file == ".." ||
        file.find_first_of(std::string_view("/\0", 2)) != std::string::npos) {
      std::fprintf(stderr, "manifest file name '%s' leaves the checkpoint folder\n", file.c_str());
      std::abort();
    }
    (void)info.at("size").get<std::size_t>();
    (void)info.at("fnv1a64").get<std::string>();
  }
  return 0;
}
