#include "ssmc/pareto/dominance.hpp"

#include <algorithm>
#include <iterator>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>

namespace ssmc::pareto {

namespace {

std::vector<std::size_t> lexicographic_order(const PointSet& points) {
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto pa = points[a];
    const auto pb = points[b];
    return std::lexicographical_compare(pa.begin(), pa.end(), pb.begin(), pb.end());
  });
  return order;
}

// Staircase sweep for 3 objectives: in order of (f3, f1, f2), a point is dominated iff an earlier
// point weakly dominates it in (f1, f2) and is not equal to it in all three objectives.
std::vector<std::size_t> non_dominated_indices_3d(const PointSet& points) {
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto pa = points[a];
    const auto pb = points[b];
    if (pa[2] != pb[2]) return pa[2] < pb[2];
    if (pa[0] != pb[0]) return pa[0] < pb[0];
    return pa[1] < pb[1];
  });
  std::map<double, double> stair;  // f1 -> f2, f1 ascending, f2 descending
  std::vector<std::size_t> kept;
  std::size_t i = 0;
  while (i < order.size()) {
    // Equal points form a block: all of them are kept or none.
    std::size_t j = i + 1;
    const auto p = points[order[i]];
    while (j < order.size() && std::equal(p.begin(), p.end(), points[order[j]].begin())) ++j;
    auto it = stair.upper_bound(p[0]);
    const bool dominated = it != stair.begin() && std::prev(it)->second <= p[1];
    if (!dominated) {
      for (std::size_t k = i; k < j; ++k) kept.push_back(order[k]);
      auto first = stair.lower_bound(p[0]);
      auto last = first;
      while (last != stair.end() && last->second >= p[1]) ++last;
      stair.erase(first, last);
      stair.emplace(p[0], p[1]);
    }
    i = j;
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

bool dominated_by_any(const PointSet& points, std::span<const std::size_t> candidates,
                      std::span<const double> p) {
  for (std::size_t c : candidates) {
    if (dominates(points[c], p)) return true;
  }
  return false;
}

}  // namespace

bool dominates(std::span<const double> a, std::span<const double> b) noexcept {
  bool better = false;
  for (std::size_t j = 0; j < a.size(); ++j) {
    if (a[j] > b[j]) return false;
    if (a[j] < b[j]) better = true;
  }
  return better;
}

bool dominates(std::span<const double> a, std::span<const double> b,
               std::span<const Direction> directions) {
  if (a.size() != directions.size() || b.size() != directions.size()) {
    throw std::invalid_argument("dominates: points of size " + std::to_string(a.size()) + " and " +
                                std::to_string(b.size()) + " for " +
                                std::to_string(directions.size()) + " directions");
  }
  bool better = false;
  for (std::size_t j = 0; j < a.size(); ++j) {
    const double sign = directions[j] == Direction::maximise ? -1.0 : 1.0;
    const double x = sign * a[j];
    const double y = sign * b[j];
    if (x > y) return false;
    if (x < y) better = true;
  }
  return better;
}

bool weakly_dominates(std::span<const double> a, std::span<const double> b) noexcept {
  for (std::size_t j = 0; j < a.size(); ++j) {
    if (a[j] > b[j]) return false;
  }
  return true;
}

std::vector<std::size_t> non_dominated_indices_2d(const PointSet& points) {
  if (points.dimension() != 2) {
    throw std::invalid_argument("non_dominated_indices_2d: dimension is " +
                                std::to_string(points.dimension()) + ", not 2");
  }
  check_finite(points, "non_dominated_indices_2d");
  const std::size_t n = points.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  const double* v = points.values().data();
  std::sort(order.begin(), order.end(), [v](std::size_t a, std::size_t b) {
    if (v[2 * a] != v[2 * b]) return v[2 * a] < v[2 * b];
    return v[2 * a + 1] < v[2 * b + 1];
  });
  std::vector<std::size_t> kept;
  double best_f2 = std::numeric_limits<double>::infinity();
  double last_f1 = 0.0;
  double last_f2 = 0.0;
  bool have_last = false;
  for (std::size_t i : order) {
    const double f1 = v[2 * i];
    const double f2 = v[2 * i + 1];
    if (f2 < best_f2) {
      kept.push_back(i);
      best_f2 = f2;
    } else if (have_last && f1 == last_f1 && f2 == last_f2 && !kept.empty() &&
               v[2 * kept.back()] == f1 && v[2 * kept.back() + 1] == f2) {
      kept.push_back(i);  // a duplicate of a kept point is not dominated by it
    }
    last_f1 = f1;
    last_f2 = f2;
    have_last = true;
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

std::vector<std::size_t> non_dominated_indices(const PointSet& points) {
  check_finite(points, "non_dominated_indices");
  if (points.empty()) return {};
  if (points.dimension() == 1) {
    const auto& v = points.values();
    const double best = *std::min_element(v.begin(), v.end());
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v[i] == best) kept.push_back(i);
    }
    return kept;
  }
  if (points.dimension() == 2) return non_dominated_indices_2d(points);
  if (points.dimension() == 3) return non_dominated_indices_3d(points);
  std::vector<std::size_t> kept;
  for (std::size_t i : lexicographic_order(points)) {
    if (!dominated_by_any(points, kept, points[i])) kept.push_back(i);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

PointSet non_dominated(const PointSet& points) {
  return points.subset(non_dominated_indices(points));
}

std::vector<std::vector<std::size_t>> non_dominated_sort(const PointSet& points) {
  check_finite(points, "non_dominated_sort");
  std::vector<std::vector<std::size_t>> fronts;
  for (std::size_t i : lexicographic_order(points)) {
    const auto p = points[i];
    // Fronts are ordered so that if front k has no point dominating p, no later front has one.
    // Search the last point added to each front first: with lexicographic order it is the most
    // likely dominator.
    std::size_t low = 0;
    std::size_t high = fronts.size();
    while (low < high) {
      const std::size_t mid = (low + high) / 2;
      bool dominated = false;
      for (auto it = fronts[mid].rbegin(); it != fronts[mid].rend(); ++it) {
        if (dominates(points[*it], p)) {
          dominated = true;
          break;
        }
      }
      if (dominated) {
        low = mid + 1;
      } else {
        high = mid;
      }
    }
    if (low == fronts.size()) fronts.emplace_back();
    fronts[low].push_back(i);
  }
  for (auto& front : fronts) std::sort(front.begin(), front.end());
  return fronts;
}

std::vector<double> crowding_distance(const PointSet& points) {
  check_finite(points, "crowding_distance");
  const std::size_t n = points.size();
  std::vector<double> distance(n, 0.0);
  if (n == 0) return distance;
  constexpr double infinity = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> order(n);
  for (std::size_t j = 0; j < points.dimension(); ++j) {
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return points[a][j] < points[b][j]; });
    const double low = points[order.front()][j];
    const double high = points[order.back()][j];
    distance[order.front()] = infinity;
    distance[order.back()] = infinity;
    const double range = high - low;
    if (range <= 0.0) continue;
    for (std::size_t k = 1; k + 1 < n; ++k) {
      distance[order[k]] += (points[order[k + 1]][j] - points[order[k - 1]][j]) / range;
    }
  }
  return distance;
}

}  // namespace ssmc::pareto
