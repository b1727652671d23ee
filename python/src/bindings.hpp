#pragma once
// What the binding files of the `ssmc._core` module share: one bind_* function per concept (each in
// the file named for it) and the conversions they all use. docs/python.md describes the module.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ssmc/scenario.hpp"

namespace ssmc::python {

namespace py = pybind11;

void bind_scenario(py::module_& m);
void bind_env(py::module_& m);
void bind_vector_env(py::module_& m);
void bind_episode(py::module_& m);
void bind_problem(py::module_& m);
void bind_solve(py::module_& m);
void bind_pareto(py::module_& m);
void bind_front(py::module_& m);
void bind_results(py::module_& m);
void bind_bench(py::module_& m);
void bind_random(py::module_& m);

// A scenario from what Python callers pass: None (the embedded defaults), an ssmc.Scenario, a
// path (str or os.PathLike) or a TOML text (a str with a newline or an '='). Throws ScenarioError
// as `ssmc scenario check` would.
Scenario scenario_from(const py::object& source);

// Numpy copies (float64) of C++ values.
py::array_t<double> to_array(const std::vector<double>& values);
py::array_t<double> to_array(const std::vector<Eigen::Vector3d>& points);  // shape (n, 3)
py::array_t<bool> to_array(const std::vector<bool>& values);
py::array_t<double> to_array(const Eigen::MatrixXd& matrix);  // shape (rows, cols)

// A float64 vector from any array-like; ValueError naming `what` and the shape it had when it is
// not one-dimensional (its size and non-finite entries are left to the C++ checks).
py::array_t<double, py::array::c_style | py::array::forcecast> as_vector(const py::handle& values,
                                                                         const char* what);

}  // namespace ssmc::python
