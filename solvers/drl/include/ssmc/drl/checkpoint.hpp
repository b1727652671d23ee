#pragma once
// Checkpoints of deep-RL agents: one directory holding manifest.json (format, version, algorithm,
// sizes, counters, the agent's configuration and a size + FNV-1a hash of every other file),
// tensors.pt (network parameters and buffers, optimiser states, loose tensors; LibTorch archive)
// and one .bin file per binary blob (replay buffer, RNG states). A checkpoint is written to
// `dir.tmp`, fsynced, and exchanged with `dir` atomically (publish_directory), so an interrupted
// save leaves the previous checkpoint intact. Loading checks format, algorithm, hashes, parameter
// names and shapes, and throws std::invalid_argument saying which of them failed.
#include <filesystem>
#include <functional>
#include <map>
#include <span>
#include <sstream>
#include <string>

#include <torch/torch.h>
#include <nlohmann/json.hpp>

#include "ssmc/drl/checkpoint_manifest.hpp"
#include "ssmc/random.hpp"

namespace ssmc::drl {

class CheckpointWriter {
 public:
  CheckpointWriter(std::filesystem::path dir, std::string algorithm);

  // Free-form metadata (sizes, counters, configuration); keys "format", "version", "algorithm"
  // and "files" are reserved.
  nlohmann::json& manifest() { return manifest_; }
  void add_module(const std::string& name, const torch::nn::Module& module);
  void add_optimizer(const std::string& name, const torch::optim::Optimizer& optimizer);
  void add_tensor(const std::string& name, const torch::Tensor& tensor);
  void add_blob(const std::string& name, std::string bytes);
  void add_rng(const std::string& name, const Rng& rng);
  // Writes everything; the writer is spent afterwards.
  void commit();
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  nlohmann::json manifest_;
  torch::serialize::OutputArchive archive_;
  std::map<std::string, std::string> blobs_;
  bool committed_ = false;
};

class CheckpointReader {
 public:
  // Throws std::invalid_argument when `dir` has no manifest, another format or version, another
  // algorithm than `expected_algorithm` (empty accepts any), or a file whose size or hash differs.
  CheckpointReader(std::filesystem::path dir, const std::string& expected_algorithm);

  const nlohmann::json& manifest() const { return manifest_; }
  std::string algorithm() const { return manifest_.at("algorithm").get<std::string>(); }
  // Copies every parameter and buffer of `module` from the checkpoint; a missing name or a shape
  // mismatch throws std::invalid_argument naming it.
  void load_module(const std::string& name, torch::nn::Module& module);
  void load_optimizer(const std::string& name, torch::optim::Optimizer& optimizer);
  torch::Tensor tensor(const std::string& name);
  std::string blob(const std::string& name) const;
  Rng rng(const std::string& name) const;

  // Throws std::invalid_argument unless manifest()[key] == value (sizes of the agent).
  void require(const std::string& key, const nlohmann::json& value) const;
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  nlohmann::json manifest_;
  torch::serialize::InputArchive archive_;
};

// An agent's checkpointed members, listed once (the agent's `members` function) and walked either
// by a writer (save) or by a reader (load), so that save and load cannot drift apart. Every call
// names one member; on load it is restored from the checkpoint under that name.
class CheckpointMembers {
 public:
  explicit CheckpointMembers(CheckpointWriter& writer) : writer_(&writer) {}
  explicit CheckpointMembers(CheckpointReader& reader) : reader_(&reader) {}
  bool loading() const { return reader_ != nullptr; }

  // A size or setting the agent was built with: written; on load it must be equal (require).
  void fixed(const std::string& key, const nlohmann::json& value);
  // Written for the reader of the folder only (e.g. the whole configuration); not read back.
  void note(const std::string& key, const nlohmann::json& value);
  // A counter or value of the manifest, restored on load.
  template <class T>
  void value(const std::string& key, T& member) {
    if (writer_) {
      writer_->manifest()[key] = member;
    } else {
      member = manifest_at(key).template get<T>();
    }
  }
  void module(const std::string& name, torch::nn::Module& module);
  void optimizer(const std::string& name, torch::optim::Optimizer& optimizer);
  // A loose tensor; on load it must have the member's shape and is copied into it.
  void tensor(const std::string& name, torch::Tensor& member);
  // Doubles kept as one float64 tensor; on load there must be as many.
  void doubles(const std::string& name, std::span<double> values);
  // An object with write(std::ostream&) const and read(std::istream&), as one binary blob.
  template <class T>
  void blob(const std::string& name, T& member) {
    if (writer_) {
      std::ostringstream out;
      member.write(out);
      writer_->add_blob(name, out.str());
    } else {
      std::istringstream in(reader_->blob(name));
      member.read(in);
    }
  }
  void rng(const std::string& name, Rng& member);

 private:
  const nlohmann::json& manifest_at(const std::string& key) const;

  CheckpointWriter* writer_ = nullptr;
  CheckpointReader* reader_ = nullptr;
};

// An agent's save() and load(): its one list of members (`members`) walked by a writer and
// committed, or by a reader.
void save_members(const std::filesystem::path& dir, const std::string& algorithm,
                  const std::function<void(CheckpointMembers&)>& members);
void load_members(const std::filesystem::path& dir, const std::string& algorithm,
                  const std::function<void(CheckpointMembers&)>& members);

// Makes the complete folder `staged` visible as `dir` in one atomic step (renameat2 with
// RENAME_EXCHANGE, then the previous folder is removed; a plain rename when `dir` is new), syncing
// both folders: a crash at any moment leaves `dir` either the previous or the new folder, whole.
void publish_directory(const std::filesystem::path& staged, const std::filesystem::path& dir);

// Reads only the manifest (the CLI uses it to rebuild the agent before loading it).
nlohmann::json read_checkpoint_manifest(const std::filesystem::path& dir);

}  // namespace ssmc::drl
