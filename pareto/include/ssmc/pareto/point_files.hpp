#pragma once
// Point files as `ssmc pareto hv` reads them: a front-format CSV (docs/front_format.md, reference
// in natural units and directions) or plain rows of minimised objective values (comma or blank
// separated, '#' comments, an optional header line).
#include <filesystem>
#include <string>
#include <vector>

#include "ssmc/pareto/point_set.hpp"

namespace ssmc::pareto {

// Plain minimisation rows; throws naming file and line.
PointSet read_plain_points(const std::filesystem::path& path);
// The hypervolume of the (feasible) points of a point file.
double hypervolume_of_file(const std::filesystem::path& path, const std::vector<double>& reference);
// A value as the front format writes it: the shortest text that reads back as the same double.
std::string format_value(double value);

}  // namespace ssmc::pareto
