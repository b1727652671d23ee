#pragma once
// Exact hypervolume (the Lebesgue measure of the region dominated by the points and bounded by the
// reference point), all objectives minimised. The reference point must bound every point: p_j <=
// r_j for every point and objective, or std::invalid_argument is thrown naming the point. Points on
// the boundary (some p_j == r_j) contribute nothing. Algorithms:
//   2 objectives: sort + sweep, O(n log n).
//   3 objectives: sweep in f3 over a balanced-tree staircase of (f1, f2), O(n log n)
//                 (Beume, Fonseca, Lopez-Ibanez, Paquete, Vahrenhold 2009).
//   4+ objectives: WFG with slicing on the last objective (While, Bradstreet, Barone 2012), the
//                 recursion ending in the 3-objective algorithm.
#include <span>
#include <vector>

#include "ssmc/pareto/point_set.hpp"

namespace ssmc::pareto {

// Dispatches on points.dimension(). Throws when reference.size() differs from the dimension, the
// reference or a point is not finite (check_finite), a point is not bounded by the reference, or
// the hypervolume overflows a double (a finite reference far from the points: inf is no answer).
double hypervolume(const PointSet& points, std::span<const double> reference);

double hypervolume_2d(const PointSet& points, std::span<const double> reference);
double hypervolume_3d(const PointSet& points, std::span<const double> reference);
// Any dimension >= 2 (the reference the higher-dimensional method is checked against).
double hypervolume_wfg(const PointSet& points, std::span<const double> reference);

// The exclusive contribution of each point: HV(all) - HV(all without it). A point weakly dominated
// by another (including a duplicate) contributes 0. O(n log n) for 2 objectives; otherwise one
// limit-set hypervolume per point (WFG's exclhv). Throws as hypervolume() does, overflow included.
std::vector<double> exclusive_contributions(const PointSet& points,
                                            std::span<const double> reference);

// Throws std::invalid_argument unless `reference` and every point are finite and `reference`
// bounds every point (see above).
void check_reference(const PointSet& points, std::span<const double> reference);

}  // namespace ssmc::pareto
