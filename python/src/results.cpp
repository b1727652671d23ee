// ssmc.read_results: the runs and metrics of a result store (docs/experiments.md, "Database
// schema"), opened through the C++ ResultStore (its checks: an ssmc store of this schema version,
// not damaged) and read with its metric_rows() query (the store owns every query of the schema).
// python/ssmc/frames.py makes the tidy DataFrame.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "ssmc/experiments/result_store.hpp"

namespace ssmc::python {

void bind_results(py::module_& m) {
  m.def(
      "_read_results",
      [](const std::string& path) {
        auto store = experiments::ResultStore::open_existing(path);
        const char* names[] = {"experiment", "run_key", "solver",  "kind",       "name",   "seed",
                               "status",     "wall_s",  "options", "parameters", "metric", "value"};
        std::vector<py::list> columns(std::size(names));
        for (const auto& row : store.metric_rows()) {
          columns[0].append(row.experiment);
          columns[1].append(row.run_key);
          columns[2].append(row.solver);
          columns[3].append(row.kind);
          columns[4].append(row.name);
          columns[5].append(row.seed);
          columns[6].append(row.status);
          columns[7].append(row.wall_s);
          columns[8].append(row.options_json);
          columns[9].append(row.parameters_json);
          columns[10].append(row.metric ? py::object(py::str(*row.metric))
                                        : py::object(py::none()));
          columns[11].append(row.value);
        }
        py::dict out;
        for (std::size_t k = 0; k < columns.size(); ++k) out[names[k]] = columns[k];
        return out;
      },
      py::arg("path"));
}

}  // namespace ssmc::python
