// ssmc.read_results: the runs and metrics of a result store (docs/experiments.md, "Database
// schema"), opened through the C++ ResultStore (its checks: an ssmc store of this schema version,
// not damaged) and read with its connection. python/ssmc/frames.py makes the tidy DataFrame.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "ssmc/experiments/result_store.hpp"

namespace ssmc::python {

void bind_results(py::module_& m) {
  m.def(
      "_read_results",
      [](const std::string& path) {
        auto store = experiments::ResultStore::open_existing(path);
        auto statement = store.connection().prepare(
            "SELECT r.experiment, r.run_key, r.solver, r.kind, r.name, r.seed, r.status, "
            "r.wall_s, r.options, c.parameters, m.name, m.value FROM runs r "
            "LEFT JOIN cells c ON c.experiment = r.experiment AND "
            "c.parameters_hash = r.parameters_hash "
            "LEFT JOIN metrics m ON m.run_key = r.run_key "
            "ORDER BY r.experiment, r.solver, r.seed, r.run_key, m.name");
        const char* names[] = {"experiment", "run_key", "solver",  "kind",       "name",   "seed",
                               "status",     "wall_s",  "options", "parameters", "metric", "value"};
        std::vector<py::list> columns(std::size(names));
        while (statement.step()) {
          for (int k = 0; k < 5; ++k) columns[k].append(statement.text(k));
          columns[5].append(statement.integer(5));
          columns[6].append(statement.text(6));
          columns[7].append(statement.real(7));
          columns[8].append(statement.text(8));
          columns[9].append(statement.is_null(9) ? std::string("{}") : statement.text(9));
          columns[10].append(statement.is_null(10) ? py::object(py::none())
                                                   : py::object(py::str(statement.text(10))));
          columns[11].append(statement.real(11));
        }
        py::dict out;
        for (std::size_t k = 0; k < columns.size(); ++k) out[names[k]] = columns[k];
        return out;
      },
      py::arg("path"));
}

}  // namespace ssmc::python
