#pragma once
// Result files are written atomically: the content goes to a temporary file beside the target,
// is flushed to disk, and is renamed over the target, and the directory is synced, so a crash
// leaves the old or the new file, never a torn one. The one atomic writer of ssmc (the pareto
// module's is this one), and the one reader of a whole file.
#include <filesystem>
#include <string>
#include <string_view>

namespace ssmc {

// Throws std::runtime_error naming the path and the system error on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// The whole file, bytes as they are. Throws std::invalid_argument naming the path when it cannot
// be opened.
std::string read_file(const std::filesystem::path& path);

}  // namespace ssmc
