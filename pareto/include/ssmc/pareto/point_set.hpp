#pragma once
// A set of objective vectors, all minimised, stored row-major in one buffer. The algorithms of this
// module (dominance, hypervolume, indicators) work on PointSets; Fronts with their per-objective
// directions are converted once by minimisation_points() so no algorithm juggles signs.
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace ssmc::pareto {

class PointSet {
 public:
  PointSet() = default;
  // Throws std::invalid_argument when dimension is 0.
  explicit PointSet(std::size_t dimension);
  // Throws when dimension is 0 or the buffer size is not a multiple of it.
  PointSet(std::size_t dimension, std::vector<double> row_major);
  // Throws when the rows are empty-dimensional or of different lengths. An empty `rows` needs
  // `dimension`.
  static PointSet from_rows(const std::vector<std::vector<double>>& rows,
                            std::size_t dimension = 0);

  std::size_t dimension() const noexcept { return dimension_; }
  std::size_t size() const noexcept { return dimension_ == 0 ? 0 : values_.size() / dimension_; }
  bool empty() const noexcept { return values_.empty(); }

  std::span<const double> operator[](std::size_t i) const noexcept {
    return {values_.data() + i * dimension_, dimension_};
  }
  std::span<double> operator[](std::size_t i) noexcept {
    return {values_.data() + i * dimension_, dimension_};
  }
  const std::vector<double>& values() const noexcept { return values_; }

  // Throws when point.size() differs from dimension().
  void push_back(std::span<const double> point);
  void reserve(std::size_t points) { values_.reserve(points * dimension_); }
  PointSet subset(std::span<const std::size_t> indices) const;
  std::vector<std::vector<double>> rows() const;

 private:
  std::size_t dimension_ = 0;
  std::vector<double> values_;
};

// Every algorithm of this module takes finite objectives only: a NaN compares false with every
// number, so dominance, sorting and distances would give order-dependent or NaN results, and an
// infinity makes hypervolumes and distances infinite. Throws std::invalid_argument naming `what`
// (the function and set), the first non-finite point's index and objective, and the value:
// "what: point 0, objective 1 is nan; every objective must be finite".
void check_finite(const PointSet& points, std::string_view what);

}  // namespace ssmc::pareto
