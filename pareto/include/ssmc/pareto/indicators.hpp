#pragma once
// Quality indicators other than the hypervolume, all on minimised PointSets. `approximation` is the
// front being judged, `reference` the reference front (e.g. the true front or the non-dominated
// union of all compared fronts). Each throws std::invalid_argument on empty sets, mismatched
// dimensions, a point that is not finite (check_finite: the message names the set, the point and
// the objective), or a result that overflows a double (points far apart: normalise them).
#include "ssmc/pareto/point_set.hpp"

namespace ssmc::pareto {

// Generational distance (Van Veldhuizen & Lamont 1998) with p = 1: the mean over the approximation
// of the Euclidean distance to the nearest reference point.
double generational_distance(const PointSet& approximation, const PointSet& reference);

// Inverted generational distance (Coello & Reyes Sierra 2004): the mean over the reference of the
// Euclidean distance to the nearest approximation point.
double inverted_generational_distance(const PointSet& approximation, const PointSet& reference);

// IGD+ (Ishibuchi, Masuda, Tanigaki, Nojima 2015): IGD with the distance d+(a, z) =
// sqrt(sum_j max(a_j - z_j, 0)^2), which only counts where a is worse than z; weakly
// Pareto-compliant.
double inverted_generational_distance_plus(const PointSet& approximation,
                                           const PointSet& reference);

// Additive epsilon indicator I_eps+ (Zitzler, Thiele, Laumanns, Fonseca, da Fonseca 2003): the
// smallest eps such that every reference point is weakly dominated by some approximation point
// shifted by -eps: max_z min_a max_j (a_j - z_j).
double additive_epsilon(const PointSet& approximation, const PointSet& reference);

// Spacing (Schott 1995): the sample standard deviation of d_i = min_{k != i} sum_j |a_ij - a_kj|.
// Needs at least 2 points.
double spacing(const PointSet& approximation);

// Coverage C(A, B) (Zitzler & Thiele 1999): the fraction of B weakly dominated by at least one
// point of A. C(A, B) = 1 means A covers B; C is not symmetric.
double coverage(const PointSet& a, const PointSet& b);

}  // namespace ssmc::pareto
