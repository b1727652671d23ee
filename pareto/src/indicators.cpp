#include "ssmc/pareto/indicators.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "ssmc/pareto/detail/point_tree.hpp"
#include "ssmc/pareto/dominance.hpp"

namespace ssmc::pareto {

namespace {

void check_pair(const PointSet& a, const PointSet& b, const char* indicator) {
  if (a.empty() || b.empty()) {
    throw std::invalid_argument(std::string(indicator) + ": the " +
                                (a.empty() ? "approximation" : "reference") +
                                " set is empty; it needs at least one point");
  }
  if (a.dimension() != b.dimension()) {
    throw std::invalid_argument(std::string(indicator) + ": sets have " +
                                std::to_string(a.dimension()) + " and " +
                                std::to_string(b.dimension()) + " objectives");
  }
  check_finite(a, std::string(indicator) + ": approximation");
  check_finite(b, std::string(indicator) + ": reference");
}

// Finite points a long way apart (1e200 and -1e200) have a distance or a sum of squares above the
// largest double: the indicator would read inf, or NaN in spacing's deviation. Refused instead.
double finite_indicator(double value, const char* indicator) {
  if (std::isfinite(value)) return value;
  throw std::invalid_argument(std::string(indicator) +
                              ": the result overflows a double (distances between the points "
                              "are above " +
                              "1.8e308 or their squares overflow); normalise the objectives");
}

// Both distances are the square root of a sum of squares. The searches minimise the sum and take
// the root once: sqrt is monotone, so the root of the least sum is the least root, bit for bit.
// (Lambdas, so the searches inline them.)
constexpr auto squared_euclidean = [](std::span<const double> a, std::span<const double> b) {
  double sum = 0.0;
  for (std::size_t j = 0; j < a.size(); ++j) sum += (a[j] - b[j]) * (a[j] - b[j]);
  return sum;
};

// d+(a, z) of IGD+: only where a is worse than z
constexpr auto squared_plus_distance = [](std::span<const double> a, std::span<const double> z) {
  double sum = 0.0;
  for (std::size_t j = 0; j < a.size(); ++j) {
    const double worse = std::max(a[j] - z[j], 0.0);
    sum += worse * worse;
  }
  return sum;
};

// Lower bounds over a box [lo, hi] of the sums above, to `q`: the same formulas with each
// coordinate of the box's point replaced by the box edge nearer to q (see detail/point_tree.hpp
// for why that is never above the sum of a point inside).
constexpr auto squared_euclidean_bound = [](std::span<const double> lo, std::span<const double> hi,
                                            std::span<const double> q) {
  double sum = 0.0;
  for (std::size_t j = 0; j < q.size(); ++j) {
    const double gap = detail::box_gap(q[j], lo[j], hi[j]);
    sum += gap * gap;
  }
  return sum;
};

constexpr auto squared_plus_distance_bound = [](std::span<const double> lo, std::span<const double>,
                                                std::span<const double> z) {
  return squared_plus_distance(lo, z);  // a_j >= lo_j in every objective
};

// Below this many pairs a scan of every pair is faster than building a tree; above it the k-d tree
// (detail/point_tree.hpp) returns the same minima in O(log n) per point on fronts.
constexpr std::size_t scan_pairs = 4096;

// A tree's boxes need ordered coordinates: every indicator has refused non-finite points first.
bool use_tree(const PointSet& from, const PointSet& to) {
  return from.size() * to.size() > scan_pairs;
}

// mean over `from` of the distance to the nearest point of `to`: sqrt(squared(to point, from
// point)), summed in the order of `from`
template <class Squared, class Bound>
double mean_nearest(const PointSet& from, const PointSet& to, Squared squared, Bound bound) {
  double total = 0.0;
  if (!use_tree(from, to)) {
    for (std::size_t i = 0; i < from.size(); ++i) {
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < to.size(); ++k)
        nearest = std::min(nearest, squared(to[k], from[i]));
      total += std::sqrt(nearest);
    }
    return total / static_cast<double>(from.size());
  }
  const detail::PointTree tree(to);
  for (std::size_t i = 0; i < from.size(); ++i) {
    const auto q = from[i];
    total += std::sqrt(tree.minimum(
        [&](std::span<const double> p) { return squared(p, q); },
        [&](std::span<const double> lo, std::span<const double> hi) { return bound(lo, hi, q); }));
  }
  return total / static_cast<double>(from.size());
}

}  // namespace

double generational_distance(const PointSet& approximation, const PointSet& reference) {
  check_pair(approximation, reference, "generational_distance");
  return finite_indicator(
      mean_nearest(approximation, reference, squared_euclidean, squared_euclidean_bound),
      "generational_distance");
}

double inverted_generational_distance(const PointSet& approximation, const PointSet& reference) {
  check_pair(approximation, reference, "inverted_generational_distance");
  return finite_indicator(
      mean_nearest(reference, approximation, squared_euclidean, squared_euclidean_bound),
      "inverted_generational_distance");
}

double inverted_generational_distance_plus(const PointSet& approximation,
                                           const PointSet& reference) {
  check_pair(approximation, reference, "inverted_generational_distance_plus");
  // d+(a, z): `to` supplies a, `from` supplies z.
  return finite_indicator(
      mean_nearest(reference, approximation, squared_plus_distance, squared_plus_distance_bound),
      "inverted_generational_distance_plus");
}

double additive_epsilon(const PointSet& approximation, const PointSet& reference) {
  check_pair(approximation, reference, "additive_epsilon");
  auto shift = [](std::span<const double> a, std::span<const double> z) {
    double most = -std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < z.size(); ++j) most = std::max(most, a[j] - z[j]);
    return most;
  };
  double worst = -std::numeric_limits<double>::infinity();
  if (!use_tree(reference, approximation)) {
    for (std::size_t r = 0; r < reference.size(); ++r) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < approximation.size(); ++i)
        best = std::min(best, shift(approximation[i], reference[r]));
      worst = std::max(worst, best);
    }
    return finite_indicator(worst, "additive_epsilon");
  }
  const detail::PointTree tree(approximation);
  for (std::size_t r = 0; r < reference.size(); ++r) {
    const auto z = reference[r];
    const double best = tree.minimum([&](std::span<const double> a) { return shift(a, z); },
                                     [&](std::span<const double> lo, std::span<const double>) {
                                       return shift(lo, z);  // a_j >= lo_j in every objective
                                     });
    worst = std::max(worst, best);
  }
  return finite_indicator(worst, "additive_epsilon");
}

double spacing(const PointSet& approximation) {
  const std::size_t n = approximation.size();
  if (n < 2) {
    throw std::invalid_argument("spacing needs at least 2 points, got " + std::to_string(n));
  }
  check_finite(approximation, "spacing");
  const std::size_t m = approximation.dimension();
  auto l1 = [m](std::span<const double> a, std::span<const double> b) {
    double sum = 0.0;
    for (std::size_t j = 0; j < m; ++j) sum += std::abs(a[j] - b[j]);
    return sum;
  };
  std::vector<double> d(n, std::numeric_limits<double>::infinity());
  if (!use_tree(approximation, approximation)) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < n; ++k) {
        if (k == i) continue;
        d[i] = std::min(d[i], l1(approximation[i], approximation[k]));
      }
    }
  } else {
    const detail::PointTree tree(approximation);
    for (std::size_t i = 0; i < n; ++i) {
      const auto q = approximation[i];
      d[i] = tree.minimum([&](std::span<const double> p) { return l1(q, p); },
                          [&](std::span<const double> lo, std::span<const double> hi) {
                            double sum = 0.0;
                            for (std::size_t j = 0; j < m; ++j)
                              sum += detail::box_gap(q[j], lo[j], hi[j]);
                            return sum;
                          },
                          i);
    }
  }
  double mean = 0.0;
  for (double x : d) mean += x;
  mean /= static_cast<double>(n);
  double sum = 0.0;
  for (double x : d) sum += (x - mean) * (x - mean);
  return finite_indicator(std::sqrt(sum / static_cast<double>(n - 1)), "spacing");
}

double coverage(const PointSet& a, const PointSet& b) {
  if (b.empty()) throw std::invalid_argument("coverage C(A, B): B is empty");
  if (!a.empty() && a.dimension() != b.dimension()) {
    throw std::invalid_argument("coverage: sets have " + std::to_string(a.dimension()) + " and " +
                                std::to_string(b.dimension()) + " objectives");
  }
  check_finite(a, "coverage: A");
  check_finite(b, "coverage: B");
  std::size_t covered = 0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (weakly_dominates(a[i], b[k])) {
        ++covered;
        break;
      }
    }
  }
  return static_cast<double>(covered) / static_cast<double>(b.size());
}

}  // namespace ssmc::pareto
