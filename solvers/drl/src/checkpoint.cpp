#include "ssmc/drl/checkpoint.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <stdio.h>  // renameat2, RENAME_EXCHANGE (glibc 2.28)
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace ssmc::drl {

namespace fs = std::filesystem;

namespace {

void write_file_synced(const fs::path& path, const std::string& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0)
    throw std::runtime_error("cannot sync " + path.string() + ": " + std::strerror(errno));
}

void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("checkpoint file missing: " + path.string());
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

static_assert(std::is_trivially_copyable_v<Rng>, "Rng state is saved as its bytes");

}  // namespace

CheckpointWriter::CheckpointWriter(fs::path dir, std::string algorithm) : dir_(std::move(dir)) {
  manifest_["format"] = checkpoint_format;
  manifest_["version"] = checkpoint_version;
  manifest_["algorithm"] = std::move(algorithm);
}

void CheckpointWriter::add_module(const std::string& name, const torch::nn::Module& module) {
  for (const auto& p : module.named_parameters(true))
    archive_.write("module." + name + ".param." + p.key(), p.value().detach());
  for (const auto& b : module.named_buffers(true))
    archive_.write("module." + name + ".buffer." + b.key(), b.value(), /*is_buffer=*/true);
}

void CheckpointWriter::add_optimizer(const std::string& name,
                                     const torch::optim::Optimizer& optimizer) {
  torch::serialize::OutputArchive sub;
  optimizer.save(sub);
  archive_.write("optimizer." + name, sub);
}

void CheckpointWriter::add_tensor(const std::string& name, const torch::Tensor& tensor) {
  archive_.write("tensor." + name, tensor.detach());
}

void CheckpointWriter::add_blob(const std::string& name, std::string bytes) {
  blobs_[name] = std::move(bytes);
}

void CheckpointWriter::add_rng(const std::string& name, const Rng& rng) {
  std::string bytes(sizeof(Rng), '\0');
  std::memcpy(bytes.data(), &rng, sizeof(Rng));
  // Not the tail padding after the last member (whatever the stack held there): equal generators
  // must give equal checkpoint files, or a resumed run cannot be checked against an uninterrupted
  // one.
  constexpr std::size_t used = 4 * sizeof(std::uint64_t) + sizeof(double) + sizeof(bool);
  static_assert(sizeof(Rng) >= used, "Rng holds its state, the spare normal and its flag");
  std::fill(bytes.begin() + used, bytes.end(), '\0');
  add_blob("rng." + name, std::move(bytes));
}

void CheckpointWriter::commit() {
  if (committed_) throw std::logic_error("CheckpointWriter::commit called twice");
  committed_ = true;
  const fs::path tmp = dir_.string() + ".tmp";
  const fs::path old = dir_.string() + ".old";
  fs::remove_all(tmp);
  fs::create_directories(tmp);

  nlohmann::json files = nlohmann::json::object();
  std::ostringstream tensors;
  archive_.save_to(tensors);
  std::map<std::string, std::string> all;
  for (auto& [name, bytes] : blobs_) all[name + ".bin"] = std::move(bytes);
  all["tensors.pt"] = tensors.str();
  for (const auto& [file, bytes] : all) {
    write_file_synced(tmp / file, bytes);
    files[file] = {{"size", bytes.size()}, {"fnv1a64", fnv1a64_hex(bytes)}};
  }
  manifest_["files"] = files;
  write_file_synced(tmp / "manifest.json", manifest_.dump(2) + "\n");
  sync_directory(tmp);

  fs::remove_all(old);
  publish_directory(tmp, dir_);
}

void publish_directory(const fs::path& staged, const fs::path& dir) {
  const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
  sync_directory(staged);
  if (fs::exists(dir)) {
    // One atomic exchange: at every moment `dir` names either the old or the new folder.
    if (::renameat2(AT_FDCWD, staged.c_str(), AT_FDCWD, dir.c_str(), RENAME_EXCHANGE) == 0) {
      sync_directory(parent);
      fs::remove_all(staged);  // now the previous folder
    } else if (errno == EINVAL || errno == ENOSYS || errno == ENOTSUP) {
      // A file system without the exchange (some network ones): two renames, the previous
      // folder kept as DIR.old until the new one is in place (--resume looks there too).
      const fs::path old = dir.string() + ".old";
      fs::remove_all(old);
      fs::rename(dir, old);
      fs::rename(staged, dir);
      sync_directory(parent);
      fs::remove_all(old);
    } else {
      throw std::runtime_error(fmt::format("cannot replace {} by {}: {}", dir.string(),
                                           staged.string(), std::strerror(errno)));
    }
  } else {
    fs::rename(staged, dir);
  }
  sync_directory(parent);
}

void save_members(const fs::path& dir, const std::string& algorithm,
                  const std::function<void(CheckpointMembers&)>& members) {
  CheckpointWriter writer(dir, algorithm);
  CheckpointMembers m(writer);
  members(m);
  writer.commit();
}

void load_members(const fs::path& dir, const std::string& algorithm,
                  const std::function<void(CheckpointMembers&)>& members) {
  CheckpointReader reader(dir, algorithm);
  CheckpointMembers m(reader);
  members(m);
}

nlohmann::json read_checkpoint_manifest(const fs::path& dir) {
  const fs::path path = dir / "manifest.json";
  if (!fs::exists(path))
    throw std::invalid_argument(
        fmt::format("{} is not a checkpoint: it has no manifest.json", dir.string()));
  return parse_checkpoint_manifest(read_file(path), dir);
}

CheckpointReader::CheckpointReader(fs::path dir, const std::string& expected_algorithm)
    : dir_(std::move(dir)), manifest_(read_checkpoint_manifest(dir_)) {
  if (!expected_algorithm.empty() && algorithm() != expected_algorithm)
    throw std::invalid_argument(
        fmt::format("checkpoint {} was written by algorithm \"{}\", not \"{}\"", dir_.string(),
                    algorithm(), expected_algorithm));
  for (const auto& [file, info] : manifest_.at("files").items()) {
    const std::string bytes = read_file(dir_ / file);
    if (bytes.size() != info.at("size").get<std::size_t>() ||
        fnv1a64_hex(bytes) != info.at("fnv1a64").get<std::string>())
      throw std::invalid_argument(fmt::format(
          "checkpoint {} is corrupt: {} has {} bytes and hash {}, the manifest says {} and {}",
          dir_.string(), file, bytes.size(), fnv1a64_hex(bytes), info.at("size").dump(),
          info.at("fnv1a64").get<std::string>()));
  }
  try {
    archive_.load_from((dir_ / "tensors.pt").string());
  } catch (const c10::Error& e) {
    throw std::invalid_argument("checkpoint " + dir_.string() + ": tensors.pt is unreadable (" +
                                e.what_without_backtrace() + ")");
  }
}

void CheckpointReader::load_module(const std::string& name, torch::nn::Module& module) {
  torch::NoGradGuard no_grad;
  auto load = [&](const std::string& key, torch::Tensor& target, bool is_buffer) {
    torch::Tensor stored;
    if (!archive_.try_read(key, stored, is_buffer))
      throw std::invalid_argument(
          fmt::format("checkpoint {} has no tensor {} (written for another network layout)",
                      dir_.string(), key));
    if (!stored.sizes().equals(target.sizes()))
      throw std::invalid_argument(fmt::format(
          "checkpoint {}: {} has shape {}, this agent's has {} (other sizes or hyper-parameters)",
          dir_.string(), key, fmt::join(stored.sizes(), "x"), fmt::join(target.sizes(), "x")));
    target.copy_(stored);
  };
  for (auto& p : module.named_parameters(true))
    load("module." + name + ".param." + p.key(), p.value(), false);
  for (auto& b : module.named_buffers(true))
    load("module." + name + ".buffer." + b.key(), b.value(), true);
}

void CheckpointReader::load_optimizer(const std::string& name, torch::optim::Optimizer& optimizer) {
  torch::serialize::InputArchive sub;
  if (!archive_.try_read("optimizer." + name, sub))
    throw std::invalid_argument("checkpoint " + dir_.string() + " has no optimiser " + name);
  try {
    optimizer.load(sub);
  } catch (const c10::Error& e) {
    throw std::invalid_argument("checkpoint " + dir_.string() + ": optimiser " + name +
                                " does not fit (" + e.what_without_backtrace() + ")");
  }
  // LibTorch's loader matches states to parameters by position only; a moment estimate of
  // another shape would fail at the next step with a message naming no file.
  for (const auto& group : optimizer.param_groups())
    for (const auto& p : group.params()) {
      const auto found = optimizer.state().find(c10::guts::to_string(p.unsafeGetTensorImpl()));
      if (found == optimizer.state().end()) continue;
      const auto* adam = dynamic_cast<const torch::optim::AdamParamState*>(found->second.get());
      if (adam != nullptr && adam->exp_avg().defined() &&
          !adam->exp_avg().sizes().equals(p.sizes()))
        throw std::invalid_argument(fmt::format(
            "checkpoint {}: optimiser {} holds a state of {} values for a parameter of {}",
            dir_.string(), name, adam->exp_avg().numel(), p.numel()));
    }
}

torch::Tensor CheckpointReader::tensor(const std::string& name) {
  torch::Tensor t;
  if (!archive_.try_read("tensor." + name, t))
    throw std::invalid_argument("checkpoint " + dir_.string() + " has no tensor " + name);
  return t;
}

std::string CheckpointReader::blob(const std::string& name) const {
  const std::string file = name + ".bin";
  if (!manifest_.at("files").contains(file))
    throw std::invalid_argument("checkpoint " + dir_.string() + " has no " + file);
  return read_file(dir_ / file);
}

Rng CheckpointReader::rng(const std::string& name) const {
  const std::string bytes = blob("rng." + name);
  if (bytes.size() != sizeof(Rng))
    throw std::invalid_argument("checkpoint " + dir_.string() + ": RNG state " + name +
                                " has the wrong size");
  Rng rng(0);
  std::memcpy(static_cast<void*>(&rng), bytes.data(), sizeof(Rng));
  return rng;
}

void CheckpointReader::require(const std::string& key, const nlohmann::json& value) const {
  if (!manifest_.contains(key) || manifest_.at(key) != value)
    throw std::invalid_argument(
        fmt::format("checkpoint {} has {} = {}, this agent needs {}", dir_.string(), key,
                    manifest_.contains(key) ? manifest_.at(key).dump() : "none", value.dump()));
}

void CheckpointMembers::fixed(const std::string& key, const nlohmann::json& value) {
  if (writer_)
    writer_->manifest()[key] = value;
  else
    reader_->require(key, value);
}

void CheckpointMembers::note(const std::string& key, const nlohmann::json& value) {
  if (writer_) writer_->manifest()[key] = value;
}

const nlohmann::json& CheckpointMembers::manifest_at(const std::string& key) const {
  const nlohmann::json& m = reader_->manifest();
  if (!m.contains(key))
    throw std::invalid_argument("checkpoint " + reader_->dir().string() +
                                ": manifest.json has no " + key);
  return m.at(key);
}

void CheckpointMembers::module(const std::string& name, torch::nn::Module& module) {
  if (writer_)
    writer_->add_module(name, module);
  else
    reader_->load_module(name, module);
}

void CheckpointMembers::optimizer(const std::string& name, torch::optim::Optimizer& optimizer) {
  if (writer_)
    writer_->add_optimizer(name, optimizer);
  else
    reader_->load_optimizer(name, optimizer);
}

void CheckpointMembers::tensor(const std::string& name, torch::Tensor& member) {
  if (writer_) return writer_->add_tensor(name, member);
  const torch::Tensor stored = reader_->tensor(name);
  if (!stored.sizes().equals(member.sizes()))
    throw std::invalid_argument(fmt::format(
        "checkpoint {}: tensor {} has shape {}, this agent's {}", reader_->dir().string(), name,
        fmt::join(stored.sizes(), "x"), fmt::join(member.sizes(), "x")));
  torch::NoGradGuard no_grad;
  member.copy_(stored);
}

void CheckpointMembers::doubles(const std::string& name, std::span<double> values) {
  if (writer_)
    return writer_->add_tensor(
        name, torch::tensor(std::vector<double>(values.begin(), values.end()), torch::kFloat64));
  const torch::Tensor stored = reader_->tensor(name);
  if (stored.numel() != static_cast<std::int64_t>(values.size()) ||
      stored.scalar_type() != torch::kFloat64)
    throw std::invalid_argument(fmt::format("checkpoint {}: tensor {} must hold {} float64 values",
                                            reader_->dir().string(), name, values.size()));
  const torch::Tensor flat = stored.contiguous();
  std::copy_n(flat.data_ptr<double>(), values.size(), values.begin());
}

void CheckpointMembers::rng(const std::string& name, Rng& member) {
  if (writer_)
    writer_->add_rng(name, member);
  else
    member = reader_->rng(name);
}

}  // namespace ssmc::drl
