// The pareto library (pareto/include/ssmc/pareto/) on numpy arrays: point sets are (n, d) arrays
// of minimised objectives, the reference a d-vector. python/ssmc/pareto.py adds directions.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "ssmc/pareto/dominance.hpp"
#include "ssmc/pareto/hypervolume.hpp"
#include "ssmc/pareto/indicators.hpp"
#include "ssmc/pareto/point_set.hpp"
#include "ssmc/pareto/statistics.hpp"

namespace ssmc::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

pareto::PointSet point_set(const Array& points, const char* what) {
  if (points.ndim() != 2 || points.shape(1) == 0)
    throw std::invalid_argument(std::string(what) +
                                ": expected an (n, d) array of objective vectors, d >= 1");
  const auto d = static_cast<std::size_t>(points.shape(1));
  return pareto::PointSet(d, std::vector<double>(points.data(), points.data() + points.size()));
}

std::vector<double> vector_of(const Array& v, const char* what) {
  if (v.ndim() != 1)
    throw std::invalid_argument(std::string(what) + ": expected a 1-dimensional array");
  return {v.data(), v.data() + v.size()};
}

}  // namespace

void bind_pareto(py::module_& m) {
  auto p =
      m.def_submodule("pareto", "Minimised point sets: hypervolume, contributions, indicators");
  p.def(
      "hypervolume",
      [](const Array& points, const Array& reference) {
        const pareto::PointSet s = point_set(points, "hypervolume: points");
        const std::vector<double> r = vector_of(reference, "hypervolume: reference");
        py::gil_scoped_release release;
        return pareto::hypervolume(s, r);
      },
      py::arg("points"), py::arg("reference"));
  p.def(
      "exclusive_contributions",
      [](const Array& points, const Array& reference) {
        const pareto::PointSet s = point_set(points, "exclusive_contributions: points");
        const std::vector<double> r = vector_of(reference, "exclusive_contributions: reference");
        std::vector<double> c;
        {
          py::gil_scoped_release release;
          c = pareto::exclusive_contributions(s, r);
        }
        return to_array(c);
      },
      py::arg("points"), py::arg("reference"));
  p.def(
      "non_dominated_indices",
      [](const Array& points) {
        return pareto::non_dominated_indices(point_set(points, "non_dominated_indices: points"));
      },
      py::arg("points"));
  p.def(
      "non_dominated_sort",
      [](const Array& points) {
        return pareto::non_dominated_sort(point_set(points, "non_dominated_sort: points"));
      },
      py::arg("points"));
  p.def(
      "crowding_distance",
      [](const Array& points) {
        return to_array(pareto::crowding_distance(point_set(points, "crowding_distance: points")));
      },
      py::arg("points"));
  auto indicator = [&p](const char* name,
                        double (*f)(const pareto::PointSet&, const pareto::PointSet&)) {
    p.def(
        name,
        [f, name](const Array& a, const Array& b) {
          return f(point_set(a, name), point_set(b, name));
        },
        py::arg("approximation"), py::arg("reference"));
  };
  indicator("generational_distance", &pareto::generational_distance);
  indicator("inverted_generational_distance", &pareto::inverted_generational_distance);
  indicator("inverted_generational_distance_plus", &pareto::inverted_generational_distance_plus);
  indicator("additive_epsilon", &pareto::additive_epsilon);
  indicator("coverage", &pareto::coverage);
  p.def("confidence_half_width_95", &pareto::confidence_half_width_95, py::arg("std"), py::arg("n"),
        "Half-width of the 95 % Student-t interval of a mean of n values of sample standard "
        "deviation std (NaN for n < 2), as the report tables give it.");
  p.def(
      "mean_interval_95",
      [](const Array& values) {
        const pareto::MeanInterval m =
            pareto::mean_interval_95(vector_of(values, "mean_interval_95: values"));
        return py::make_tuple(m.count, m.mean, m.half_width);
      },
      py::arg("values"),
      "(count, mean, half-width) of the values that are not NaN: the report's mean and 95 % "
      "Student-t half-width (mean NaN without a value, half-width NaN below 2 values).");
  p.def(
      "spacing", [](const Array& a) { return pareto::spacing(point_set(a, "spacing")); },
      py::arg("approximation"));
}

}  // namespace ssmc::python
