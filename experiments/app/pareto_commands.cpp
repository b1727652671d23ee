// `ssmc pareto hv` and `ssmc pareto compare` on the pareto library (commands.hpp).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "ssmc/pareto/compare.hpp"
#include "ssmc/pareto/point_files.hpp"
#include "ssmc/pareto/runs.hpp"

namespace ssmc::cli {
namespace {

struct HvArgs {
  std::vector<double> reference;
  std::string file;
};

struct CompareArgs {
  std::vector<std::string> files;
  std::string out;
  std::vector<double> reference;
  double offset = 0.1;
};

}  // namespace

void add_pareto_commands(CLI::App& app, std::ostream& out) {
  CLI::App* pareto = app.add_subcommand("pareto", "Pareto fronts: hypervolume and comparisons");
  pareto->require_subcommand(1);

  auto hv_args = std::make_shared<HvArgs>();
  CLI::App* hv = pareto->add_subcommand(
      "hv", "Hypervolume of the points in FILE (front format, or plain minimised rows)");
  hv->add_option("--ref", hv_args->reference,
                 "Reference point R1,R2,... (front format: natural units and directions)")
      ->required()
      ->delimiter(',');
  hv->add_option("file", hv_args->file, "Points file")->required()->check(CLI::ExistingFile);
  hv->callback([hv_args, &out] {
    out << pareto::format_value(pareto::hypervolume_of_file(hv_args->file, hv_args->reference))
        << '\n';
  });

  auto cmp_args = std::make_shared<CompareArgs>();
  CLI::App* cmp = pareto->add_subcommand(
      "compare", "Compare solvers across seeds: HV median [IQR], IGD+, rank, p-value, A12");
  cmp->add_option("files", cmp_args->files, "Front-format CSV files")
      ->required()
      ->check(CLI::ExistingFile);
  cmp->add_option("--out", cmp_args->out, "Directory for table.csv, table.json, table.md");
  cmp->add_option("--ref", cmp_args->reference,
                  "User reference point (natural units); default: union nadir + offset")
      ->delimiter(',');
  cmp->add_option("--offset", cmp_args->offset,
                  "Offset added to the normalised union nadir (default 0.1)");
  cmp->callback([cmp_args, &out] {
    const std::vector<std::filesystem::path> files(cmp_args->files.begin(), cmp_args->files.end());
    pareto::CompareOptions options;
    options.reference = cmp_args->reference.empty()
                            ? pareto::ReferencePolicy::union_nadir(cmp_args->offset)
                            : pareto::ReferencePolicy::user(cmp_args->reference);
    const pareto::Comparison comparison = pareto::compare(pareto::read_runs(files), options);
    out << pareto::format_comparison_text(comparison);
    if (!cmp_args->out.empty()) {
      pareto::write_comparison(comparison, cmp_args->out);
      out << "wrote " << cmp_args->out << "/{table.csv,table.json,table.md,runs.csv}\n";
    }
  });
}

}  // namespace ssmc::cli
