// ssmc.read_results: the tables of a result store (docs/experiments.md, "Database schema"),
// opened through the C++ ResultStore (its checks: an ssmc store of this schema version, not
// damaged) and read with its queries (the store owns every query of the schema; Python holds
// none). Each table comes as typed columns, so python/ssmc/frames.py declares every DataFrame
// column's dtype from the store's column type, never from the values.
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdint>

#include "bindings.hpp"
#include "ssmc/experiments/result_store.hpp"

namespace ssmc::python {
namespace {

using experiments::ColumnType;
using experiments::ResultStore;

const char* type_name(ColumnType type) {
  switch (type) {
    case ColumnType::integer:
      return "int64";
    case ColumnType::unsigned_integer:
      return "uint64";
    case ColumnType::real:
      return "float64";
    case ColumnType::boolean:
      return "bool";
    case ColumnType::text:
      break;
  }
  return "object";
}

// Python's filter values: an int for an integer column, a str for a text one.
experiments::TableFilters filters_of(const py::dict& filters) {
  experiments::TableFilters out;
  for (const auto& [key, value] : filters) {
    const auto name = py::cast<std::string>(key);
    if (py::hasattr(value, "__index__"))  // int, bool and numpy's integers
      out[name] = py::cast<std::int64_t>(value.attr("__index__")());
    else if (py::isinstance<py::str>(value))
      out[name] = py::cast<std::string>(value);
    else
      throw std::invalid_argument(
          "filter " + name + ": expected an int or a str, got " +
          py::cast<std::string>(py::str(value.get_type().attr("__name__"))));
  }
  return out;
}

// {name: (dtype, values)} in table order: numpy arrays for numbers, lists of str or None for text.
py::dict columns_of(const experiments::StoredTable& table) {
  py::dict out;
  for (const auto& c : table.columns) {
    py::object values;
    switch (c.type) {
      case ColumnType::real:
        values = to_array(c.reals);
        break;
      case ColumnType::text: {
        py::list texts(c.texts.size());
        for (std::size_t k = 0; k < c.texts.size(); ++k)
          texts[k] = c.texts[k] ? py::object(py::str(*c.texts[k])) : py::object(py::none());
        values = texts;
        break;
      }
      case ColumnType::unsigned_integer: {
        // The uint64 seed that SQLite's signed 64 bits hold, bit for bit.
        py::array_t<std::uint64_t> seeds(static_cast<py::ssize_t>(c.integers.size()));
        std::transform(c.integers.begin(), c.integers.end(), seeds.mutable_data(),
                       [](std::int64_t v) { return static_cast<std::uint64_t>(v); });
        values = seeds;
        break;
      }
      default: {
        py::array_t<std::int64_t> integers(static_cast<py::ssize_t>(c.integers.size()));
        std::copy(c.integers.begin(), c.integers.end(), integers.mutable_data());
        values = integers;
        break;
      }
    }
    out[py::str(c.name)] = py::make_tuple(type_name(c.type), values);
  }
  return out;
}

py::dict metric_rows_of(ResultStore& store, const py::dict& filters) {
  const char* names[] = {"experiment", "run_key", "solver",  "kind",       "name",   "seed",
                         "status",     "wall_s",  "options", "parameters", "metric", "value"};
  std::vector<py::list> columns(std::size(names));
  for (const auto& row : store.metric_rows(filters_of(filters))) {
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
    columns[10].append(row.metric ? py::object(py::str(*row.metric)) : py::object(py::none()));
    columns[11].append(row.value);
  }
  py::dict out;
  for (std::size_t k = 0; k < columns.size(); ++k) out[names[k]] = columns[k];
  return out;
}

}  // namespace

void bind_results(py::module_& m) {
  static py::exception<experiments::ForeignDatabaseError> foreign(m, "ResultStoreError",
                                                                  PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const experiments::ForeignDatabaseError& e) {
      foreign(e.what());
    }
  });
  py::class_<ResultStore>(m, "ResultStore",
                          "An open result store (ssmc.open_results): the store's checks run once, "
                          "when it is opened; ssmc.read_results reads its tables.")
      .def(py::init([](const std::string& path) {
             return std::make_unique<ResultStore>(ResultStore::open_existing(path));
           }),
           py::arg("path"),
           "Opens an existing store; ResultStoreError (a ValueError) for a file that is not an "
           "ssmc result store of this schema version or is damaged, ValueError for a missing one.")
      .def_property_readonly(
          "path", [](const ResultStore& s) { return s.path().string(); }, "The database file.")
      .def("_results", &metric_rows_of, py::arg("filters"))
      .def(
          "_table",
          [](ResultStore& s, const std::string& table, const py::dict& filters) {
            return columns_of(s.read_table(table, filters_of(filters)));
          },
          py::arg("table"), py::arg("filters"));
  m.def("_table_names", &ResultStore::table_names);
  m.def("_filter_names", &ResultStore::filter_names, py::arg("table"));
}

}  // namespace ssmc::python
