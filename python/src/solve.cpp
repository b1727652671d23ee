// ssmc.solve: one offline cell of the method registry, exactly as `ssmc solve` runs it
// (experiments/src/cli.cpp): the options checked as a study's are, the solver of
// solvers/include/ssmc/solvers/registry.hpp run on the SSMCMOP of (scenario, seed) in the mode
// asked for, and every returned point played on the realised episode into a front row
// (solvers::offline_front). python/ssmc/frames.py turns the rows into a DataFrame.
#include <pybind11/stl.h>

#include <nlohmann/json.hpp>

#include "front.hpp"
#include "ssmc/experiments/cell.hpp"
#include "ssmc/experiments/cell_kinds.hpp"
#include "ssmc/solvers/registry.hpp"

namespace ssmc::python {
namespace {

nlohmann::json to_json(const py::handle& value, const std::string& key) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    const auto v = value.cast<long long>();
    if (v >= 0) return static_cast<std::uint64_t>(v);
    return static_cast<std::int64_t>(v);
  }
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json table = nlohmann::json::object();
    for (const auto& [k, v] : value.cast<py::dict>()) {
      const std::string name = py::str(k).cast<std::string>();
      table[name] = to_json(v, key + "." + name);
    }
    return table;
  }
  throw std::invalid_argument("solve: option " + key + " = " + py::repr(value).cast<std::string>() +
                              ": expected a bool, an integer, a number, a string or a dict");
}

}  // namespace

void bind_solve(py::module_& m) {
  m.def(
      "_solve",
      [](const std::string& method, const py::object& scenario, std::uint64_t seed,
         const py::dict& options) {
        nlohmann::json json = nlohmann::json::object();
        for (const auto& [k, v] : options) {
          const std::string key = py::str(k).cast<std::string>();
          json[key] = to_json(v, key);
        }
        const experiments::Cell cell =
            experiments::make_cell("solve", scenario_from(scenario), "offline", method, json, seed);
        experiments::CellResult result;
        {
          py::gil_scoped_release release;
          result = experiments::run_cell(cell);
        }
        return front_to_python(*result.front);
      },
      py::arg("method"), py::arg("scenario"), py::arg("seed"), py::arg("options"));
  m.def("solver_names", &solvers::solver_names, "The offline solvers of the registry");
  m.def(
      "solver_options",
      [] {
        std::vector<std::pair<std::string, std::string>> out;
        for (const auto& o : experiments::find_cell_kind("offline").options)
          out.emplace_back(o.name, o.doc);
        return out;
      },
      "(name, doc) of every option ssmc.solve takes");
}

}  // namespace ssmc::python
