// The compiled part of the Python package `ssmc` (python/ssmc/__init__.py re-exports it).
// Errors cross as Python exceptions with the one-line messages of the CLI: std::invalid_argument
// (ScenarioError among them) as ValueError, other std::exception as RuntimeError (pybind11's
// translation), plus ssmc.ScenarioError, a ValueError, for scenario errors.
#include "bindings.hpp"

#include "ssmc/parameter_table.hpp"

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  m.doc() = "ssmc: secure satellite-maritime communication with UAV friendly jamming (C++ core)";
  static py::exception<ssmc::ScenarioError> scenario_error(m, "ScenarioError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ssmc::ScenarioError& e) {
      scenario_error(e.what());
    }
  });
  ssmc::python::bind_scenario(m);
  ssmc::python::bind_env(m);
  ssmc::python::bind_vector_env(m);
  ssmc::python::bind_episode(m);
  ssmc::python::bind_problem(m);
  ssmc::python::bind_solve(m);
  ssmc::python::bind_pareto(m);
  ssmc::python::bind_front(m);
  ssmc::python::bind_results(m);
  ssmc::python::bind_bench(m);
  ssmc::python::bind_random(m);
}
