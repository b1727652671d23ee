#include "ssmc/pareto/point_files.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "ssmc/atomic_file.hpp"
#include "ssmc/pareto/detail/csv.hpp"
#include "ssmc/pareto/front.hpp"
#include "ssmc/pareto/front_points.hpp"
#include "ssmc/pareto/hypervolume.hpp"

namespace ssmc::pareto {

namespace {

// The first non-blank line of the text, without copying it.
std::string_view first_line(std::string_view text) {
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    const std::string_view line = text.substr(begin, end - begin);
    if (line.find_first_not_of(" \t\r") != std::string_view::npos) return line;
    begin = end + 1;
  }
  return {};
}

bool is_front_format(std::string_view text) {
  const std::string_view line = first_line(text);
  const auto first = line.find_first_not_of(" \t\r");
  return first != std::string_view::npos && line[first] == '#' &&
         line.find("directions:") != std::string_view::npos;
}

// The tokens of one plain line (separated by comma, blank, tab, semicolon), as views into it.
void split_tokens(std::string_view line, std::vector<std::string_view>& tokens) {
  tokens.clear();
  std::size_t begin = 0;
  for (std::size_t k = 0; k <= line.size(); ++k) {
    const bool separator = k == line.size() || line[k] == ',' || line[k] == ' ' ||
                           line[k] == '\t' || line[k] == ';' || line[k] == '\r';
    if (!separator) continue;
    if (k > begin) tokens.push_back(line.substr(begin, k - begin));
    begin = k + 1;
  }
}

// The feasible points of a front-format text, minimised, streamed (visit_front_csv) so that 10^6
// rows never exist as FrontPoints.
PointSet minimised_front_points(std::string_view text, const std::string& source,
                                std::vector<Direction>& directions) {
  PointSet points;
  std::vector<std::string> names;
  std::vector<double> row;
  std::size_t index = 0;
  visit_front_csv(
      text, source,
      [&](const Front& columns) {
        names = columns.objective_names;
        directions = columns.directions;
        if (names.empty()) throw std::invalid_argument("Front has no objectives");
        points = PointSet(names.size());
        row.resize(names.size());
      },
      [&](const FrontPoint& point) {
        const std::size_t i = index++;
        if (!point.feasible) return;
        for (std::size_t j = 0; j < row.size(); ++j) {
          const double v = point.objectives[j];
          if (!std::isfinite(v)) {
            throw std::invalid_argument("feasible point " + std::to_string(i) + " (solver '" +
                                        point.solver + "', seed " + std::to_string(point.seed) +
                                        ") has " + names[j] + " = " + std::to_string(v) +
                                        "; objectives must be finite");
          }
          row[j] = directions[j] == Direction::maximise ? -v : v;
        }
        points.push_back(row);
      });
  return points;
}

}  // namespace

PointSet read_plain_points(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  std::size_t line_number = 0;
  bool seen_row = false;
  std::size_t dimension = 0;
  std::vector<double> values;
  std::vector<std::string_view> tokens;
  std::vector<double> row;
  for (std::size_t begin = 0; begin < text.size();) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    const std::string_view line = std::string_view(text).substr(begin, end - begin);
    begin = end + 1;
    ++line_number;
    split_tokens(line, tokens);
    if (tokens.empty() || tokens.front().front() == '#') continue;
    row.resize(tokens.size());
    bool numeric = true;
    std::size_t bad = 0;
    for (std::size_t j = 0; j < tokens.size() && numeric; ++j) {
      numeric = detail::parse_double(tokens[j], row[j]);
      bad = j;
    }
    const std::string where = path.string() + ":" + std::to_string(line_number) + ": ";
    if (!numeric) {
      if (!seen_row) {  // a header line
        seen_row = true;
        continue;
      }
      throw std::invalid_argument(where + "column " + std::to_string(bad + 1) + ": '" +
                                  std::string(tokens[bad]) + "' is not a number");
    }
    // from_chars reads "inf" and "nan": a hypervolume of such a point is meaningless (or
    // infinite), so the row is refused here, where its line is known.
    for (std::size_t j = 0; j < row.size(); ++j) {
      if (!std::isfinite(row[j])) {
        throw std::invalid_argument(where + "column " + std::to_string(j + 1) + ": '" +
                                    std::string(tokens[j]) +
                                    "' is not a finite number; objective values must be finite");
      }
    }
    seen_row = true;
    if (dimension == 0) dimension = row.size();
    if (row.size() != dimension) {
      throw std::invalid_argument(where + "has " + std::to_string(row.size()) +
                                  " values; earlier rows have " + std::to_string(dimension));
    }
    values.insert(values.end(), row.begin(), row.end());
  }
  if (dimension == 0) throw std::invalid_argument(path.string() + ": no points");
  return PointSet(dimension, std::move(values));
}

double hypervolume_of_file(const std::filesystem::path& path,
                           const std::vector<double>& reference) {
  std::vector<Direction> directions;
  std::optional<PointSet> front_points;
  {
    const std::string text = read_file(path);  // freed before the hypervolume
    if (is_front_format(text))
      front_points = minimised_front_points(text, path.string(), directions);
  }
  if (front_points) {
    if (reference.size() != directions.size()) {
      throw std::invalid_argument("--ref has " + std::to_string(reference.size()) + " values; " +
                                  path.string() + " has " + std::to_string(directions.size()) +
                                  " objectives");
    }
    const std::vector<double> minimised = to_minimisation(reference, directions);
    try {
      return hypervolume(*front_points, minimised);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(path.string() +
                                  ": --ref (natural units: <= every maximised value, >= every "
                                  "minimised value) " +
                                  e.what());
    }
  }
  const PointSet points = read_plain_points(path);
  try {
    return hypervolume(points, reference);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path.string() + ": " + e.what());
  }
}

std::string format_value(double value) {
  return detail::format_double(value);
}

}  // namespace ssmc::pareto
