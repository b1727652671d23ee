#include "ssmc/pareto/point_set.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "ssmc/pareto/detail/csv.hpp"

namespace ssmc::pareto {

PointSet::PointSet(std::size_t dimension) : dimension_(dimension) {
  if (dimension == 0) throw std::invalid_argument("PointSet dimension is 0; it must be at least 1");
}

PointSet::PointSet(std::size_t dimension, std::vector<double> row_major)
    : dimension_(dimension), values_(std::move(row_major)) {
  if (dimension == 0) throw std::invalid_argument("PointSet dimension is 0; it must be at least 1");
  if (values_.size() % dimension != 0) {
    throw std::invalid_argument("PointSet buffer of " + std::to_string(values_.size()) +
                                " values is not a multiple of dimension " +
                                std::to_string(dimension));
  }
}

PointSet PointSet::from_rows(const std::vector<std::vector<double>>& rows, std::size_t dimension) {
  const std::size_t d = rows.empty() ? dimension : rows.front().size();
  PointSet set(d);
  set.reserve(rows.size());
  for (const auto& row : rows) set.push_back(row);
  return set;
}

void PointSet::push_back(std::span<const double> point) {
  if (point.size() != dimension_) {
    throw std::invalid_argument("point of dimension " + std::to_string(point.size()) +
                                " added to a PointSet of dimension " + std::to_string(dimension_));
  }
  values_.insert(values_.end(), point.begin(), point.end());
}

PointSet PointSet::subset(std::span<const std::size_t> indices) const {
  PointSet out(dimension_);
  out.reserve(indices.size());
  for (std::size_t i : indices) out.push_back((*this)[i]);
  return out;
}

std::vector<std::vector<double>> PointSet::rows() const {
  std::vector<std::vector<double>> out;
  out.reserve(size());
  for (std::size_t i = 0; i < size(); ++i) {
    const auto p = (*this)[i];
    out.emplace_back(p.begin(), p.end());
  }
  return out;
}

void check_finite(const PointSet& points, std::string_view what) {
  const std::vector<double>& v = points.values();
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!std::isfinite(v[k])) {
      const std::size_t d = points.dimension();
      throw std::invalid_argument(std::string(what) + ": point " + std::to_string(k / d) +
                                  ", objective " + std::to_string(k % d) + " is " +
                                  detail::format_double(v[k]) + "; every objective must be finite");
    }
  }
}

}  // namespace ssmc::pareto
