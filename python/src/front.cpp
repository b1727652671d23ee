// Front rows between Python and the front format: ssmc.read_front's columns, ssmc.FrontPoint,
// ssmc.played_front_point (the one way a played result becomes a row, played_point.hpp)
// and ssmc.write_front (the format's atomic writer), so a Python agent's front goes into
// `ssmc pareto compare` beside the C++ agents'.
#include "front.hpp"

#include <pybind11/stl.h>

#include <algorithm>

#include "ssmc/episode.hpp"
#include "ssmc/played_point.hpp"

namespace ssmc::python {

py::dict front_to_python(const pareto::Front& front) {
  std::vector<std::string> extra_names;
  for (const auto& p : front.points)
    for (const auto& [key, value] : p.extras)
      if (std::find(extra_names.begin(), extra_names.end(), key) == extra_names.end())
        extra_names.push_back(key);
  py::list solver, scenario, seed, weight, feasible;
  std::vector<py::list> objectives(front.objective_count()), extras(extra_names.size());
  for (const auto& p : front.points) {
    solver.append(p.solver);
    scenario.append(p.scenario);
    seed.append(p.seed);
    weight.append(p.weight);
    for (std::size_t j = 0; j < objectives.size(); ++j) objectives[j].append(p.objectives[j]);
    feasible.append(p.feasible);
    for (std::size_t k = 0; k < extra_names.size(); ++k) {
      const std::string* v = p.extra(extra_names[k]);
      extras[k].append(v ? py::object(py::str(*v)) : py::object(py::none()));
    }
  }
  py::dict columns;
  columns["solver"] = solver;
  columns["scenario"] = scenario;
  columns["seed"] = seed;
  columns["weight"] = weight;
  for (std::size_t j = 0; j < objectives.size(); ++j)
    columns[py::str(front.objective_names[j])] = objectives[j];
  columns["feasible"] = feasible;
  for (std::size_t k = 0; k < extra_names.size(); ++k) columns[py::str(extra_names[k])] = extras[k];
  py::list directions;
  for (auto d : front.directions) directions.append(std::string(pareto::to_string(d)));
  py::dict out;
  out["objective_names"] = front.objective_names;
  out["directions"] = directions;
  out["columns"] = columns;
  return out;
}

void bind_front(py::module_& m) {
  py::class_<pareto::FrontPoint>(m, "FrontPoint", "One row of a front (docs/front_format.md)")
      .def_readonly("solver", &pareto::FrontPoint::solver)
      .def_readonly("scenario", &pareto::FrontPoint::scenario)
      .def_readonly("seed", &pareto::FrontPoint::seed)
      .def_readonly("weight", &pareto::FrontPoint::weight)
      .def_readonly("objectives", &pareto::FrontPoint::objectives)
      .def_readonly("feasible", &pareto::FrontPoint::feasible)
      .def_property_readonly("extras",
                             [](const pareto::FrontPoint& p) {
                               py::dict d;
                               for (const auto& [k, v] : p.extras) d[py::str(k)] = v;
                               return d;
                             })
      .def("__repr__", [](const pareto::FrontPoint& p) {
        std::string text = "ssmc.FrontPoint(solver='" + p.solver +
                           "', seed=" + std::to_string(p.seed) + ", objectives=[";
        for (std::size_t j = 0; j < p.objectives.size(); ++j)
          text += (j ? ", " : "") + py::repr(py::float_(p.objectives[j])).cast<std::string>();
        return text + "], feasible=" + (p.feasible ? "True" : "False") + ")";
      });

  m.def(
      "_read_front",
      [](const std::string& path) { return front_to_python(pareto::read_front_csv(path)); },
      py::arg("path"));
  m.def(
      "_front_columns",
      [](const std::vector<pareto::FrontPoint>& points) {
        pareto::Front front = pareto::make_ssmc_front();
        front.points = points;
        front.validate();
        return front_to_python(front);
      },
      py::arg("points"));
  m.def(
      "played_front_point",
      [](const std::vector<EpisodeResult>& episodes, const py::object& scenario,
         const std::string& solver, std::uint64_t seed, double weight) {
        if (episodes.empty())
          throw std::invalid_argument("played_front_point: no episodes; a row needs at least one");
        const Scenario s = scenario_from(scenario);
        return played_front_point<pareto::FrontPoint>(episodes, s, scenario_key(s), solver, seed,
                                                      weight);
      },
      py::arg("episodes"), py::arg("scenario"), py::arg("solver"), py::arg("seed"),
      py::arg("weight") = std::numeric_limits<double>::quiet_NaN(),
      "The front row of played episodes: mean f1 and f2, the feasibility verdict and the "
      "violation share, as every C++ family makes it");
  m.def(
      "write_front",
      [](const std::string& path, const std::vector<pareto::FrontPoint>& points) {
        pareto::Front front = pareto::make_ssmc_front();
        front.points = points;
        front.validate();
        pareto::write_front_csv(path, front);
      },
      py::arg("path"), py::arg("points"),
      "Writes an SSMC front (f1 maximised, f2 minimised) of FrontPoints, atomically");
}

}  // namespace ssmc::python
