// ssmc.Scenario: a validated scenario (docs/scenario.md) from the defaults, a file or a TOML text,
// and the conversions every binding file uses.
#include <pybind11/stl.h>

#include <cmath>
#include <cstring>

#include "bindings.hpp"

namespace ssmc::python {

Scenario scenario_from(const py::object& source) {
  if (source.is_none()) return default_scenario();
  if (py::isinstance<Scenario>(source)) return source.cast<Scenario>();
  if (py::hasattr(source, "__fspath__"))
    return load_scenario(py::str(source.attr("__fspath__")()).cast<std::string>());
  if (py::isinstance<py::str>(source)) {
    const std::string text = source.cast<std::string>();
    if (text.find('\n') != std::string::npos || text.find('=') != std::string::npos)
      return parse_scenario(text, "<string>");
    return load_scenario(text);
  }
  throw std::invalid_argument(
      "scenario: expected None, an ssmc.Scenario, a path or a TOML text, got " +
      py::str(py::type::of(source).attr("__name__")).cast<std::string>());
}

// Allocated empty and filled: pybind11's constructor from a pointer makes a second array to copy
// into, which doubles the cost of an info dict.
py::array_t<double> to_array(const std::vector<double>& values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  if (!values.empty())
    std::memcpy(out.mutable_data(), values.data(), values.size() * sizeof(double));
  return out;
}

py::array_t<double> to_array(const std::vector<Eigen::Vector3d>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  double* p = out.mutable_data();
  for (const auto& v : points) {
    *p++ = v.x();
    *p++ = v.y();
    *p++ = v.z();
  }
  return out;
}

py::array_t<bool> to_array(const std::vector<bool>& values) {
  py::array_t<bool> out(static_cast<py::ssize_t>(values.size()));
  bool* p = out.mutable_data();
  for (bool v : values) *p++ = v;
  return out;
}

py::array_t<double> to_array(const Eigen::MatrixXd& matrix) {
  py::array_t<double> out(
      {static_cast<py::ssize_t>(matrix.rows()), static_cast<py::ssize_t>(matrix.cols())});
  auto view = out.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < matrix.rows(); ++i)
    for (Eigen::Index j = 0; j < matrix.cols(); ++j) view(i, j) = matrix(i, j);
  return out;
}

py::array_t<double, py::array::c_style | py::array::forcecast> as_vector(const py::handle& values,
                                                                         const char* what) {
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  Array a = Array::ensure(values);
  if (!a) throw std::invalid_argument(std::string(what) + ": expected an array of numbers");
  if (a.ndim() != 1) {
    std::string shape = "(";
    for (py::ssize_t k = 0; k < a.ndim(); ++k)
      shape += (k ? ", " : "") + std::to_string(a.shape(k));
    shape += ")";
    throw std::invalid_argument(std::string(what) + ": expected a 1-dimensional array, got shape " +
                                shape);
  }
  return a;
}

void bind_scenario(py::module_& m) {
  py::class_<Scenario>(m, "Scenario",
                       "A validated scenario (docs/scenario.md): Scenario() the embedded defaults, "
                       "Scenario(path) a TOML file, Scenario(text) a TOML text.")
      .def(py::init([](const py::object& source) { return scenario_from(source); }),
           py::arg("source") = py::none())
      .def_property_readonly("name", [](const Scenario& s) { return s.name; })
      .def_property_readonly(
          "hash", [](const Scenario& s) { return scenario_hash(s); },
          "16 hex digits: the scenario column of every front row")
      .def_property_readonly("slot_count", &Scenario::slot_count)
      .def_property_readonly("uav_count", [](const Scenario& s) { return s.uavs.size(); })
      .def_property_readonly("alice_count", [](const Scenario& s) { return s.alices.size(); })
      .def_property_readonly("eve_count", [](const Scenario& s) { return s.eves.size(); })
      .def("to_toml", &to_toml, py::arg("with_comments") = false,
           "The scenario as TOML (Scenario(text) reads it back)")
      .def("__repr__", [](const Scenario& s) {
        return "ssmc.Scenario(name='" + s.name + "', hash='" + scenario_hash(s) + "')";
      });
}

}  // namespace ssmc::python
