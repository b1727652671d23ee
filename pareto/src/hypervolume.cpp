#include "ssmc/pareto/hypervolume.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory_resource>
#include <numeric>
#include <set>
#include <stdexcept>
#include <string>

#include "ssmc/pareto/detail/csv.hpp"
#include "ssmc/pareto/detail/hv_kernels.hpp"

namespace ssmc::pareto {

namespace detail {

double hv2d_kernel(std::vector<double>& xy, double rx, double ry) {
  const std::size_t n = xy.size() / 2;
  if (n == 0) return 0.0;
  // Sort (x, y) pairs by x, then y; then each point lowering the running minimum of y adds the
  // strip between its y and that minimum, from its x to the reference.
  struct Pair {
    double x, y;
  };
  static_assert(sizeof(Pair) == 2 * sizeof(double));
  Pair* pairs = reinterpret_cast<Pair*>(xy.data());
  std::sort(pairs, pairs + n,
            [](const Pair& a, const Pair& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  double volume = 0.0;
  double y_min = ry;
  for (std::size_t i = 0; i < n; ++i) {
    if (pairs[i].y < y_min) {
      volume += (rx - pairs[i].x) * (y_min - pairs[i].y);
      y_min = pairs[i].y;
    }
  }
  return volume;
}

double hv3d_kernel(const double* xyz, std::size_t n, const double* reference) {
  Hv3dWorkspace workspace;
  return hv3d_kernel(xyz, n, reference, workspace);
}

double hv3d_kernel(const double* xyz, std::size_t n, const double* reference,
                   Hv3dWorkspace& workspace) {
  if (n == 0) return 0.0;
  using Point = Hv3dWorkspace::Point;
  std::vector<Point>& sorted = workspace.sorted;
  sorted.resize(n);
  std::memcpy(sorted.data(), xyz, n * sizeof(Point));
  std::sort(sorted.begin(), sorted.end(), [](const Point& a, const Point& b) { return a.z < b.z; });
  const double rx = reference[0];
  const double ry = reference[1];
  // The staircase of the (x, y) projections swept so far: x ascending, y descending. Its nodes come
  // from a monotonic arena over a reused buffer: each point is inserted at most once, so nothing
  // needs to be freed until the sweep ends.
  struct Step {
    double x, y;
    bool operator<(const Step& other) const { return x < other.x; }
  };
  workspace.arena.resize(std::max(workspace.arena.size(), n * 64 + 256));
  std::pmr::monotonic_buffer_resource arena(workspace.arena.data(), workspace.arena.size());
  std::pmr::set<Step> stair(&arena);
  double area = 0.0;  // area dominated by the staircase inside the reference box
  double volume = 0.0;
  double z_previous = sorted.front().z;
  for (const Point& q : sorted) {
    volume += area * (q.z - z_previous);
    z_previous = q.z;
    auto it = stair.lower_bound(Step{q.x, 0.0});                      // first step with x >= q.x
    if (it != stair.end() && it->x == q.x && it->y <= q.y) continue;  // dominated
    if (it != stair.begin() && std::prev(it)->y <= q.y) continue;     // dominated
    double y_top = it == stair.begin() ? ry : std::prev(it)->y;
    double x_from = q.x;
    double added = 0.0;
    while (it != stair.end() && it->y >= q.y) {  // steps the new point dominates
      added += (it->x - x_from) * (y_top - q.y);
      x_from = it->x;
      y_top = it->y;
      it = stair.erase(it);
    }
    const double x_to = it == stair.end() ? rx : it->x;
    added += (x_to - x_from) * (y_top - q.y);
    area += added;
    stair.emplace_hint(it, Step{q.x, q.y});
  }
  volume += area * (reference[2] - z_previous);
  return volume;
}

namespace {

// WFG with slicing: points sorted by the last objective ascending; the slab between consecutive
// values holds the (d-1)-dimensional hypervolume of the points below it, which telescopes to
//   HV = sum_i (r_last - p_i,last) * exclusive_{d-1}(p_i | p_0..p_{i-1}),
// and the exclusive part is inclusive(p_i) - HV_{d-1}(limit set), the limit set being the earlier
// points each raised to p_i componentwise (While et al. 2012, Sec. 3).
class Wfg {
 public:
  Wfg(std::size_t d, const double* reference) : reference_(reference), levels_(d + 1) {}

  double hv(const double* pts, std::size_t n, std::size_t d) {
    if (n == 0) return 0.0;
    if (d == 2) {
      std::vector<double>& xy = levels_[2].scratch;
      xy.assign(pts, pts + 2 * n);
      return hv2d_kernel(xy, reference_[0], reference_[1]);
    }
    if (d == 3) return hv3d_kernel(pts, n, reference_, hv3d_workspace_);
    Level& level = levels_[d];
    // Sort by the last objective (a copy, since the caller's buffer is reused up the recursion).
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [pts, d](std::size_t a, std::size_t b) {
      return pts[d * a + d - 1] < pts[d * b + d - 1];
    });
    std::vector<double> sorted(n * d);
    for (std::size_t k = 0; k < n; ++k) {
      std::copy(pts + d * order[k], pts + d * order[k] + d, sorted.data() + d * k);
    }
    const std::size_t e = d - 1;  // dimension of the slices
    double volume = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double* p = sorted.data() + d * i;
      double inclusive = 1.0;
      for (std::size_t j = 0; j < e; ++j) inclusive *= reference_[j] - p[j];
      std::vector<double>& limit = level.limit;
      limit.clear();
      bool covered = false;
      for (std::size_t k = 0; k < i && !covered; ++k) {
        const double* q = sorted.data() + d * k;
        bool raises_all = true;  // q weakly dominates p in the slice: p adds nothing
        for (std::size_t j = 0; j < e; ++j) {
          const double v = std::max(q[j], p[j]);
          limit.push_back(v);
          raises_all = raises_all && v == p[j];
        }
        covered = raises_all;
      }
      if (covered) continue;
      std::size_t m = limit.size() / e;
      if (e > 3) m = keep_non_dominated(limit, m, e);
      // The recursion only touches the buffers of lower levels, so `limit` stays valid.
      volume += (reference_[d - 1] - p[d - 1]) * (inclusive - hv(limit.data(), m, e));
    }
    return volume;
  }

 private:
  struct Level {
    std::vector<double> limit;
    std::vector<double> scratch;
  };

  // Branch-free comparison for the common 4-objective limit sets of 5-objective fronts.
  template <std::size_t E>
  static bool weakly_dominated_by_any(const double* kept, std::size_t count, const double* p) {
    for (std::size_t k = 0; k < count; ++k) {
      const double* q = kept + E * k;
      bool weak = true;
      for (std::size_t j = 0; j < E; ++j) weak &= q[j] <= p[j];
      if (weak) return true;
    }
    return false;
  }
  static bool weakly_dominated_by_any(const double* kept, std::size_t count, const double* p,
                                      std::size_t e) {
    for (std::size_t k = 0; k < count; ++k) {
      const double* q = kept + e * k;
      bool weak = true;
      for (std::size_t j = 0; j < e && weak; ++j) weak = q[j] <= p[j];
      if (weak) return true;
    }
    return false;
  }

  // Removes dominated points in place; returns the number kept. A dominating point has a smaller
  // coordinate sum, so after sorting by the sum each point need only be checked against the kept
  // points before it. (Rounding can tie a sum with its dominator's; then a dominated point may
  // stay, which costs time, never accuracy.)
  std::size_t keep_non_dominated(std::vector<double>& pts, std::size_t m, std::size_t e) {
    std::vector<std::pair<double, std::size_t>>& keyed = keyed_;
    keyed.resize(m);
    const double* v = pts.data();
    for (std::size_t i = 0; i < m; ++i) {
      double sum = 0.0;
      for (std::size_t j = 0; j < e; ++j) sum += v[e * i + j];
      keyed[i] = {sum, i};
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<double>& kept = kept_;
    kept.clear();
    std::size_t count = 0;
    for (const auto& [sum, i] : keyed) {
      const double* p = v + e * i;
      // weakly dominated (or equal) points add no volume
      const bool dominated = e == 4 ? weakly_dominated_by_any<4>(kept.data(), count, p)
                                    : weakly_dominated_by_any(kept.data(), count, p, e);
      if (!dominated) {
        kept.insert(kept.end(), p, p + e);
        ++count;
      }
    }
    pts.swap(kept);
    return count;
  }

  std::vector<std::pair<double, std::size_t>> keyed_;
  std::vector<double> kept_;
  const double* reference_;
  std::vector<Level> levels_;
  Hv3dWorkspace hv3d_workspace_;
};

}  // namespace

double wfg_kernel(const double* pts, std::size_t n, std::size_t d, const double* reference) {
  Wfg wfg(d, reference);
  return wfg.hv(pts, n, d);
}

}  // namespace detail

namespace {

void check_dimension(const PointSet& points, std::span<const double> reference,
                     std::size_t required, const char* function) {
  if (points.dimension() != required) {
    throw std::invalid_argument(std::string(function) + ": points have " +
                                std::to_string(points.dimension()) + " objectives, not " +
                                std::to_string(required));
  }
  check_reference(points, reference);
}

// A volume above the largest double is inf, and a difference of two such is NaN; both would pass
// for a number (the `pareto hv` of a finite but huge reference printed inf). Refused instead.
double finite_volume(double volume, std::span<const double> reference) {
  if (std::isfinite(volume)) return volume;
  std::string shown;
  for (double r : reference) shown += (shown.empty() ? "" : ", ") + detail::format_double(r);
  throw std::invalid_argument(
      "the hypervolume overflows a double (it is above " +
      detail::format_double(std::numeric_limits<double>::max()) + "): the reference point (" +
      shown + ") is too far from the points; take one nearer to them or normalise the objectives");
}

// The points strictly inside the reference box, packed; the others contribute nothing.
std::vector<double> inside(const PointSet& points, std::span<const double> reference) {
  const std::size_t d = points.dimension();
  std::vector<double> packed;
  packed.reserve(points.values().size());
  const double* v = points.values().data();
  for (std::size_t i = 0, n = points.size(); i < n; ++i) {
    const double* p = v + d * i;
    bool strictly = true;
    for (std::size_t j = 0; j < d; ++j) strictly = strictly && p[j] < reference[j];
    if (strictly) packed.insert(packed.end(), p, p + d);
  }
  return packed;
}

// O(n log n). Staircase point s_k exclusively owns part of the rectangle [s_k.x, X_k) x [s_k.y,
// Y_k) spanned by its staircase neighbours (X_k = s_{k+1}.x, Y_k = s_{k-1}.y, or the reference).
// These rectangles are disjoint, and every other point lies in at most one of them: the one whose x
// range holds it. So the contribution of s_k is the rectangle's area less the hypervolume, relative
// to (X_k, Y_k), of the other points inside it (points it dominates, weakly dominates or
// duplicates).
std::vector<double> exclusive_contributions_2d(const PointSet& points,
                                               std::span<const double> reference) {
  const std::size_t n = points.size();
  const double* v = points.values().data();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [v](std::size_t a, std::size_t b) {
    return v[2 * a] < v[2 * b] || (v[2 * a] == v[2 * b] && v[2 * a + 1] < v[2 * b + 1]);
  });
  std::vector<std::size_t> stair;  // strictly decreasing y; the first of duplicates only
  std::vector<std::size_t> others;
  double y_min = std::numeric_limits<double>::infinity();
  for (std::size_t i : order) {
    if (v[2 * i + 1] < y_min) {
      stair.push_back(i);
      y_min = v[2 * i + 1];
    } else {
      others.push_back(i);
    }
  }
  const std::size_t m = stair.size();
  std::vector<double> stair_x(m);
  for (std::size_t k = 0; k < m; ++k) stair_x[k] = v[2 * stair[k]];
  auto x_end = [&](std::size_t k) { return k + 1 < m ? stair_x[k + 1] : reference[0]; };
  auto y_end = [&](std::size_t k) { return k > 0 ? v[2 * stair[k - 1] + 1] : reference[1]; };
  std::vector<std::vector<double>> inside(m);
  for (std::size_t i : others) {
    const double qx = v[2 * i];
    const double qy = v[2 * i + 1];
    const auto it = std::upper_bound(stair_x.begin(), stair_x.end(), qx);
    const std::size_t k = static_cast<std::size_t>(it - stair_x.begin()) - 1;  // s_k.x <= qx
    if (qx < x_end(k) && qy < y_end(k)) {
      inside[k].push_back(qx);
      inside[k].push_back(qy);
    }
  }
  std::vector<double> contribution(n, 0.0);
  for (std::size_t k = 0; k < m; ++k) {
    const double px = stair_x[k];
    const double py = v[2 * stair[k] + 1];
    const double rx = x_end(k);
    const double ry = y_end(k);
    const double box = (rx - px) * (ry - py);
    contribution[stair[k]] = std::max(0.0, box - detail::hv2d_kernel(inside[k], rx, ry));
  }
  return contribution;
}

}  // namespace

void check_reference(const PointSet& points, std::span<const double> reference) {
  const std::size_t d = points.dimension();
  if (reference.size() != d) {
    throw std::invalid_argument("reference point has " + std::to_string(reference.size()) +
                                " coordinates; the points have " + std::to_string(d) +
                                " objectives");
  }
  check_finite(points, "hypervolume");
  for (std::size_t j = 0; j < d; ++j) {
    if (!std::isfinite(reference[j])) {
      throw std::invalid_argument("reference point coordinate " + std::to_string(j) + " is " +
                                  detail::format_double(reference[j]) + "; it must be finite");
    }
  }
  const double* v = points.values().data();
  for (std::size_t i = 0, n = points.size(); i < n; ++i) {
    for (std::size_t j = 0; j < d; ++j) {
      const double x = v[d * i + j];
      if (!(x <= reference[j])) {  // also rejects NaN
        throw std::invalid_argument("reference point does not bound point " + std::to_string(i) +
                                    ": objective " + std::to_string(j) + " is " +
                                    detail::format_double(x) + " > reference " +
                                    detail::format_double(reference[j]) +
                                    " (minimised; the reference must be >= every point)");
      }
    }
  }
}

double hypervolume_2d(const PointSet& points, std::span<const double> reference) {
  check_dimension(points, reference, 2, "hypervolume_2d");
  std::vector<double> xy = inside(points, reference);
  return finite_volume(detail::hv2d_kernel(xy, reference[0], reference[1]), reference);
}

double hypervolume_3d(const PointSet& points, std::span<const double> reference) {
  check_dimension(points, reference, 3, "hypervolume_3d");
  const std::vector<double> xyz = inside(points, reference);
  return finite_volume(detail::hv3d_kernel(xyz.data(), xyz.size() / 3, reference.data()),
                       reference);
}

double hypervolume_wfg(const PointSet& points, std::span<const double> reference) {
  if (points.dimension() < 2) {
    throw std::invalid_argument("hypervolume_wfg needs at least 2 objectives, got " +
                                std::to_string(points.dimension()));
  }
  check_reference(points, reference);
  const std::size_t d = points.dimension();
  const std::vector<double> packed = inside(points, reference);
  return finite_volume(detail::wfg_kernel(packed.data(), packed.size() / d, d, reference.data()),
                       reference);
}

double hypervolume(const PointSet& points, std::span<const double> reference) {
  switch (points.dimension()) {
    case 0:
      throw std::invalid_argument("hypervolume of a PointSet without objectives");
    case 1: {
      check_reference(points, reference);
      const auto& v = points.values();
      return v.empty()
                 ? 0.0
                 : finite_volume(reference[0] - *std::min_element(v.begin(), v.end()), reference);
    }
    case 2:
      return hypervolume_2d(points, reference);
    case 3:
      return hypervolume_3d(points, reference);
    default:
      return hypervolume_wfg(points, reference);
  }
}

std::vector<double> exclusive_contributions(const PointSet& points,
                                            std::span<const double> reference) {
  check_reference(points, reference);
  const std::size_t n = points.size();
  const std::size_t d = points.dimension();
  std::vector<double> contribution(n, 0.0);
  if (n == 0) return contribution;
  // Each contribution is a part of the hypervolume, so none overflows where it does not; where the
  // box from the points' minima to the reference overflows, the hypervolume tells (it throws if it
  // overflows). Only then is it computed, so a finite box costs nothing more.
  double box = 1.0;
  for (std::size_t j = 0; j < d; ++j) {
    double low = reference[j];
    for (std::size_t i = 0; i < n; ++i) low = std::min(low, points[i][j]);
    box *= reference[j] - low;
  }
  if (!std::isfinite(box)) hypervolume(points, reference);
  if (d == 1) {
    const auto& v = points.values();
    const double best = *std::min_element(v.begin(), v.end());
    if (std::count(v.begin(), v.end(), best) == 1) {
      double second = reference[0];
      for (double x : v) {
        if (x != best) second = std::min(second, x);
      }
      const auto at = std::find(v.begin(), v.end(), best) - v.begin();
      contribution[static_cast<std::size_t>(at)] = second - best;
    }
    return contribution;
  }
  if (d == 2) return exclusive_contributions_2d(points, reference);
  std::vector<double> limit;
  for (std::size_t i = 0; i < n; ++i) {
    const auto p = points[i];
    double inclusive = 1.0;
    for (std::size_t j = 0; j < d; ++j) inclusive *= reference[j] - p[j];
    if (inclusive <= 0.0) continue;
    limit.clear();
    bool covered = false;
    for (std::size_t k = 0; k < n && !covered; ++k) {
      if (k == i) continue;
      const auto q = points[k];
      bool raises_all = true;
      for (std::size_t j = 0; j < d; ++j) {
        const double v = std::max(q[j], p[j]);
        limit.push_back(v);
        raises_all = raises_all && v == p[j];
      }
      covered = raises_all;
    }
    if (covered) continue;
    const PointSet limit_set(d, limit);
    contribution[i] = std::max(0.0, inclusive - hypervolume(limit_set, reference));
  }
  return contribution;
}

}  // namespace ssmc::pareto
