#pragma once
// Reports from a result store (docs/experiments.md, "Reports"): per experiment and grid point,
// means with 95 % confidence intervals of the episode metrics, the hypervolume comparison of the
// pareto module (median [IQR], rank, Mann-Whitney p-value and A12 against the best solver), the
// constraint fulfilment table and decision latency; every front, curve, evaluation and trajectory
// as CSV for plotting.
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace ssmc::experiments {

struct ReportOptions {
  std::vector<std::string> experiments;  // empty: every experiment in the database
  std::ostream* console = nullptr;       // the summary tables are printed here when set
};

// Writes OUT/index.md and OUT/<experiment>/... (files listed in docs/experiments.md); every file
// atomically. Throws for a database that is not a result store (see ResultStore).
void write_report(const std::filesystem::path& database, const std::filesystem::path& out_dir,
                  const ReportOptions& options = {});

}  // namespace ssmc::experiments
