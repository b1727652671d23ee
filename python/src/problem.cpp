// ssmc.Ssmcmop: the SSMCMOP of one realisation (lib/include/ssmc/problem/ssmcmop.hpp) on numpy
// arrays, so that SciPy's optimisers can solve it: bounds, evaluate and the exact gradient.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "ssmc/problem/ssmcmop.hpp"
#include "ssmc/solvers/offline_mode.hpp"

namespace ssmc::python {
namespace {

std::span<const double> checked_x(
    const problem::Ssmcmop& p,
    const py::array_t<double, py::array::c_style | py::array::forcecast>& x, const char* caller) {
  if (static_cast<std::size_t>(x.size()) != p.dimension())
    throw std::invalid_argument(std::string(caller) + ": x has " + std::to_string(x.size()) +
                                " entries, expected 4 T U = " + std::to_string(p.dimension()));
  return {x.data(), static_cast<std::size_t>(x.size())};
}

}  // namespace

void bind_problem(py::module_& m) {
  py::class_<problem::Ssmcmop>(
      m, "Ssmcmop",
      "The SSMCMOP of (scenario, seed): minimise (-f1, f2) subject to inequalities <= 0. "
      "mode=None is the clairvoyant problem of the realisation; 'clairvoyant' or 'planned' the "
      "problem an offline solver of that mode sees (C6/C7 margins, forecast).")
      .def(py::init([](const py::object& scenario, std::uint64_t seed, const py::object& mode) {
             const Scenario s = scenario_from(scenario);
             if (mode.is_none()) return problem::Ssmcmop(s, seed);
             return solvers::offline_problem(s, seed,
                                             solvers::parse_offline_mode(mode.cast<std::string>()));
           }),
           py::arg("scenario") = py::none(), py::arg("seed") = 1, py::arg("mode") = py::none())
      .def_property_readonly("dimension", &problem::Ssmcmop::dimension)
      .def_property_readonly("objective_count", &problem::Ssmcmop::objective_count)
      .def_property_readonly("inequality_count", &problem::Ssmcmop::inequality_count)
      .def_property_readonly("lower_bounds",
                             [](const problem::Ssmcmop& p) { return to_array(p.bounds().lower); })
      .def_property_readonly("upper_bounds",
                             [](const problem::Ssmcmop& p) { return to_array(p.bounds().upper); })
      .def(
          "bounds",
          [](const problem::Ssmcmop& p) {
            const problem::Bounds b = p.bounds();
            return py::make_tuple(to_array(b.lower), to_array(b.upper));
          },
          "(lower, upper), as scipy.optimize.Bounds takes them")
      .def(
          "evaluate",
          [](const problem::Ssmcmop& p, const py::handle& x_in) {
            const auto x = as_vector(x_in, "Ssmcmop.evaluate: x");
            const problem::Evaluation e = p.evaluate(checked_x(p, x, "Ssmcmop.evaluate"));
            return py::make_tuple(to_array(e.objectives), to_array(e.inequalities));
          },
          py::arg("x"), "(objectives [-f1, f2], inequalities g); feasible where g <= 0")
      .def(
          "evaluate_with_gradient",
          [](const problem::Ssmcmop& p, const py::handle& x_in) {
            const auto x = as_vector(x_in, "Ssmcmop.evaluate_with_gradient: x");
            const problem::EvaluationWithGradient e =
                p.evaluate_with_gradient(checked_x(p, x, "Ssmcmop.evaluate_with_gradient"));
            return py::make_tuple(to_array(e.value.objectives), to_array(e.value.inequalities),
                                  to_array(e.objective_jacobian), to_array(e.inequality_jacobian));
          },
          py::arg("x"),
          "(objectives, inequalities, objective Jacobian (2, n), inequality Jacobian (m, n)), "
          "exact (forward-mode automatic differentiation)")
      .def(
          "hover_decision", [](const problem::Ssmcmop& p) { return to_array(p.hover_decision()); },
          "Stay at the start, power at the realised C6/C7 bound: a feasible starting point")
      .def_property_readonly("scenario", &problem::Ssmcmop::scenario);
}

}  // namespace ssmc::python
