#include "ssmc/experiments/detail/cell_execution.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <exception>

#include "ssmc/experiments/cell_kinds.hpp"

namespace ssmc::experiments::detail {

Execution execute(const Cell& cell, const std::string& worker) {
  Execution out;
  out.record.host = host_name();
  out.record.worker = worker;
  out.record.started_at = utc_now();
  const auto start = std::chrono::steady_clock::now();
  try {
    out.result = run_cell(cell);
    out.record.done = true;
  } catch (const std::exception& e) {
    out.record.done = false;
    out.record.error = e.what();
  }
  out.record.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.record.finished_at = utc_now();
  return out;
}

namespace {
std::string duration_text(double seconds) {
  const auto s = static_cast<long long>(seconds + 0.5);
  if (s < 60) return fmt::format("{}s", s);
  if (s < 3600) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
}
}  // namespace

std::string progress_note(double elapsed_s, std::size_t finished, std::size_t remaining) {
  std::string note = "elapsed " + duration_text(elapsed_s);
  if (finished > 0 && remaining > 0)
    note += ", ETA " + duration_text(elapsed_s / static_cast<double>(finished) *
                                     static_cast<double>(remaining));
  return note;
}

std::string host_name() {
  std::array<char, 256> name{};
  if (gethostname(name.data(), name.size() - 1) != 0) return "unknown";
  return name.data();
}

std::string describe(const Cell& cell) {
  return fmt::format("{} seed {}{}", cell.solver, cell.seed,
                     cell.parameters.empty() ? "" : " " + cell.parameters.dump());
}

}  // namespace ssmc::experiments::detail
