#include "ssmc/drl/checkpoint_manifest.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <string>

namespace ssmc::drl {

namespace {

// The JSON of a manifest value for an error message, cut short so the message stays one line.
std::string shown(const nlohmann::json& value) {
  std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

bool is_plain_file_name(const std::string& name) {
  return !name.empty() && name != "." && name != ".." &&
         name.find_first_of(std::string_view("/\0", 2)) == std::string::npos;
}

bool is_hash(const nlohmann::json& value) {
  if (!value.is_string()) return false;
  const auto& text = value.get_ref<const std::string&>();
  return text.size() == 16 && text.find_first_not_of("0123456789abcdef") == std::string::npos;
}

}  // namespace

nlohmann::json parse_checkpoint_manifest(std::string_view text, const std::filesystem::path& dir) {
  nlohmann::json manifest;
  try {
    manifest = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(
        fmt::format("checkpoint {}: manifest.json is corrupt ({})", dir.string(), e.what()));
  }
  // Every value is checked for its type before it is read: nlohmann's value() and get() throw
  // their own exception types, which name neither the checkpoint nor the key.
  if (!manifest.is_object() || !manifest.contains("format") ||
      manifest["format"] != checkpoint_format)
    throw std::invalid_argument(
        fmt::format("{} is not an ssmc deep-RL checkpoint (manifest format is not \"{}\")",
                    dir.string(), checkpoint_format));
  if (!manifest.contains("version") || !manifest["version"].is_number_integer() ||
      manifest["version"] != checkpoint_version)
    throw std::invalid_argument(fmt::format(
        "checkpoint {} has version {}, this build reads {}", dir.string(),
        manifest.contains("version") ? shown(manifest["version"]) : "none", checkpoint_version));
  if (!manifest.contains("algorithm") || !manifest.contains("files"))
    throw std::invalid_argument("checkpoint " + dir.string() + ": manifest lacks algorithm/files");
  if (!manifest["algorithm"].is_string() || manifest["algorithm"].get_ref<std::string&>().empty())
    throw std::invalid_argument(
        fmt::format("checkpoint {}: manifest algorithm = {} is not the name of an algorithm",
                    dir.string(), shown(manifest["algorithm"])));
  const nlohmann::json& files = manifest["files"];
  if (!files.is_object())
    throw std::invalid_argument(
        fmt::format("checkpoint {}: manifest files = {} is not an object of file entries",
                    dir.string(), shown(files)));
  for (const auto& [file, info] : files.items()) {
    if (!is_plain_file_name(file))
      throw std::invalid_argument(fmt::format(
          "checkpoint {}: manifest files names {}, which is not a file inside the checkpoint "
          "folder (no '/', '.' or '..')",
          dir.string(), shown(file)));
    if (!info.is_object() || !info.contains("size") || !info["size"].is_number_unsigned() ||
        !info.contains("fnv1a64") || !is_hash(info["fnv1a64"]))
      throw std::invalid_argument(fmt::format(
          "checkpoint {}: manifest files[{}] = {} must be {{\"size\": bytes, \"fnv1a64\": 16 "
          "hex digits}}",
          dir.string(), shown(file), shown(info)));
  }
  if (!files.contains("tensors.pt"))
    throw std::invalid_argument("checkpoint " + dir.string() +
                                ": manifest files lists no tensors.pt");
  return manifest;
}

}  // namespace ssmc::drl
