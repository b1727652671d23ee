#pragma once
// Pareto dominance, non-dominated sorting and crowding distance (Deb et al. 2002, NSGA-II).
#include <cstddef>
#include <span>
#include <vector>

#include "ssmc/pareto/front.hpp"
#include "ssmc/pareto/point_set.hpp"

namespace ssmc::pareto {

// a dominates b: no worse in every objective and better in at least one. All objectives minimised.
bool dominates(std::span<const double> a, std::span<const double> b) noexcept;
// The same with a direction per objective (natural units, no sign juggling by the caller).
bool dominates(std::span<const double> a, std::span<const double> b,
               std::span<const Direction> directions);
// a is no worse than b in every objective (minimised).
bool weakly_dominates(std::span<const double> a, std::span<const double> b) noexcept;

// The sorts, filters and crowding distance throw std::invalid_argument for a point that is not
// finite (check_finite): NaN is neither better nor worse than anything, so the result would depend
// on the order of the points.

// Indices (ascending) of the points no other point dominates; equal points are all kept.
// O(n log n) for 2 and 3 objectives, otherwise sort-then-scan (O(n^2 m) worst case).
std::vector<std::size_t> non_dominated_indices(const PointSet& points);
PointSet non_dominated(const PointSet& points);
// The 2-objective filter, O(n log n): sort by f1, sweep the running minimum of f2.
std::vector<std::size_t> non_dominated_indices_2d(const PointSet& points);

// Fronts F1, F2, ... of a non-dominated sort (each a list of ascending indices). Uses the efficient
// non-dominated sort with binary search (Zhang, Tian, Cheng, Jin 2015, ENS-BS): points sorted
// lexicographically can only be dominated by earlier ones, so each point's front is found by a
// binary search over the fronts built so far. Equal points share a front.
std::vector<std::vector<std::size_t>> non_dominated_sort(const PointSet& points);

// Crowding distance of each point of `points` (taken as one front), Deb et al. 2002 Sec. III-B:
// the sum over objectives of the normalised gap between each point's neighbours; the extreme points
// of each objective get +infinity. Objectives with zero range add nothing.
std::vector<double> crowding_distance(const PointSet& points);

}  // namespace ssmc::pareto
