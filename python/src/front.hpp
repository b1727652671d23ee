#pragma once
// Fronts (pareto/include/ssmc/pareto/front.hpp) to Python: the columns of the front format
// (docs/front_format.md) as lists, which python/ssmc/frames.py makes into a DataFrame.
#include "bindings.hpp"
#include "ssmc/pareto/front.hpp"

namespace ssmc::python {

// {"objective_names": [...], "directions": ["max"|"min", ...], "columns": {name: list}} with the
// columns in file order: solver, scenario, seed, weight, the objectives, feasible, the extras
// (union of the points' keys in order of first appearance; None where a point has none).
py::dict front_to_python(const pareto::Front& front);

}  // namespace ssmc::python
