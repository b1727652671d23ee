#include "ssmc/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace ssmc {

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  auto fail = [&](const char* what) {
    const std::string reason = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw std::runtime_error(std::string("cannot write ") + path.string() + ": " + what + ": " +
                             reason);
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("open");
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      fail("write");
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    ::close(fd);
    fail("fsync");
  }
  if (::close(fd) != 0) fail("close");
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("rename");
  // The rename lives in the directory: sync it too, so that after a power loss the directory holds
  // the new file and not the old one (file systems that cannot sync a directory say EINVAL).
  const std::filesystem::path parent = path.has_parent_path() ? path.parent_path() : ".";
  const int dir = ::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    const bool synced = ::fsync(dir) == 0 || errno == EINVAL;
    ::close(dir);
    if (!synced)
      throw std::runtime_error("cannot write " + path.string() +
                               ": fsync of its directory: " + std::strerror(errno));
  }
}

std::string read_file(const std::filesystem::path& path, std::size_t max_bytes) {
  const std::string name = "'" + path.string() + "'";
  // O_NONBLOCK: opening a pipe would otherwise wait for a writer; it is refused below, and reads of
  // a regular file ignore the flag.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    const std::string reason = std::strerror(errno);
    throw FileReadError("cannot open file " + name + ": " + reason, reason, false);
  }
  // Closed on every way out, so a refusal leaks no descriptor.
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  auto refuse = [&](const std::string& why) {
    throw FileReadError("cannot read file " + name + ": " + why, why, true);
  };
  struct stat info {};
  if (::fstat(fd, &info) != 0) refuse(std::strerror(errno));
  // A directory opens and reads as nothing, and a device or pipe may never end (/dev/zero): both
  // would pass for an empty or an endless file, so only a regular file is read.
  if (S_ISDIR(info.st_mode)) refuse("it is a directory, not a file");
  if (!S_ISREG(info.st_mode)) refuse("it is not a regular file");
  const std::string limit =
      "it is larger than the limit of " + std::to_string(max_bytes) + " bytes";
  if (static_cast<std::uintmax_t>(info.st_size) > max_bytes) refuse(limit);
  // The size read is capped, not trusted: /proc files say 0 and a file may grow while read. One
  // byte past the limit tells that it is passed.
  const std::size_t cap = max_bytes == SIZE_MAX ? SIZE_MAX : max_bytes + 1;
  std::string content(std::min<std::uintmax_t>(static_cast<std::uintmax_t>(info.st_size) + 1, cap),
                      '\0');
  std::size_t used = 0;
  while (true) {
    if (used == content.size()) {
      if (used >= cap) break;
      content.resize(std::min(cap, std::max<std::size_t>(2 * used, 4096)));
    }
    const ssize_t n = ::read(fd, content.data() + used, content.size() - used);
    if (n < 0) {
      if (errno == EINTR) continue;
      refuse(std::strerror(errno));
    }
    if (n == 0) break;
    used += static_cast<std::size_t>(n);
  }
  if (used > max_bytes) refuse(limit);
  content.resize(used);
  return content;
}

}  // namespace ssmc
