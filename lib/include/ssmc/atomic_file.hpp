#pragma once
// Result files are written atomically: the content goes to a temporary file beside the target,
// is flushed to disk, and is renamed over the target, and the directory is synced, so a crash
// leaves the old or the new file, never a torn one. The one atomic writer of ssmc (the pareto
// module's is this one), and the one reader of a whole file.
#include <cstddef>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace ssmc {

// Throws std::runtime_error naming the path and the system error on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// What read_file throws: the message names the path; reason() is the part after it and opened()
// whether the file could be opened, for callers that name the file in their own words.
class FileReadError : public std::invalid_argument {
 public:
  FileReadError(const std::string& message, std::string reason, bool opened)
      : std::invalid_argument(message), reason_(std::move(reason)), opened_(opened) {}
  const std::string& reason() const noexcept { return reason_; }
  bool opened() const noexcept { return opened_; }

 private:
  std::string reason_;
  bool opened_;
};

// The whole file, bytes as they are. Throws FileReadError naming the path and the reason
// when it cannot be opened, is a directory or not a regular file (a device or a pipe), cannot be
// read, or holds more than max_bytes (found by reading at most max_bytes + 1 bytes, so an endless
// or huge file is refused quickly).
std::string read_file(const std::filesystem::path& path,
                      std::size_t max_bytes = std::numeric_limits<std::size_t>::max());

}  // namespace ssmc
