"""The pareto library on numpy arrays (docs/pareto.md): rows are points, columns objectives; and
its statistics of a metric over seeds (the report's Student-t interval).

Every function takes minimised objectives; `maximise` (one bool per objective, or None for all
minimised) negates the maximised columns first, so natural units can be passed as they are, e.g.
hypervolume(df[["f1_secrecy_bps_hz", "f2_energy_j"]], [0.0, 200.0], maximise=[True, False]).
"""
import numpy as np

from ._core import pareto as _p


def _minimised(points, maximise, what=None):
    points = np.array(points, dtype=np.float64, ndmin=2)
    if what is not None and points.ndim == 2 and not np.isfinite(points).all():
        # The C++ functions refuse it too (after the negation below); here the value is named as
        # the caller wrote it, not negated.
        i, j = np.argwhere(~np.isfinite(points))[0]
        value = float(points[i, j])
        raise ValueError(f"{what}: point {i}, objective {j} is {value!r}; every objective must "
                         "be finite")
    if maximise is not None:
        sign = np.where(np.asarray(maximise, dtype=bool), -1.0, 1.0)
        if sign.shape != (points.shape[1],):
            raise ValueError(f"maximise has {sign.size} entries; the points have "
                             f"{points.shape[1]} objectives")
        points = points * sign
    return points


def _pair(what, approximation, reference, maximise):
    return (_minimised(approximation, maximise, what + ": approximation"),
            _minimised(reference, maximise, what + ": reference"))


def _reference(reference, maximise):
    return _minimised(np.asarray(reference, dtype=np.float64)[None, :], maximise)[0]


def hypervolume(points, reference, maximise=None) -> float:
    """Exact hypervolume of `points` bounded by `reference` (which must bound every point)."""
    return _p.hypervolume(_minimised(points, maximise, "hypervolume"),
                          _reference(reference, maximise))


def exclusive_contributions(points, reference, maximise=None) -> np.ndarray:
    """HV(all) - HV(all without point i), for each point i."""
    return _p.exclusive_contributions(_minimised(points, maximise, "exclusive_contributions"),
                                      _reference(reference, maximise))


def non_dominated_indices(points, maximise=None) -> np.ndarray:
    """Ascending indices of the points no other point dominates."""
    points = _minimised(points, maximise, "non_dominated_indices")
    return np.asarray(_p.non_dominated_indices(points), dtype=np.intp)


def non_dominated_sort(points, maximise=None) -> list:
    """Fronts F1, F2, ... of a non-dominated sort, each an array of indices."""
    return [np.asarray(f, dtype=np.intp)
            for f in _p.non_dominated_sort(_minimised(points, maximise, "non_dominated_sort"))]


def crowding_distance(points, maximise=None) -> np.ndarray:
    return _p.crowding_distance(_minimised(points, maximise, "crowding_distance"))


def generational_distance(approximation, reference, maximise=None) -> float:
    return _p.generational_distance(
        *_pair("generational_distance", approximation, reference, maximise))


def inverted_generational_distance(approximation, reference, maximise=None) -> float:
    return _p.inverted_generational_distance(
        *_pair("inverted_generational_distance", approximation, reference, maximise))


def inverted_generational_distance_plus(approximation, reference, maximise=None) -> float:
    return _p.inverted_generational_distance_plus(
        *_pair("inverted_generational_distance_plus", approximation, reference, maximise))


def additive_epsilon(approximation, reference, maximise=None) -> float:
    return _p.additive_epsilon(
        *_pair("additive_epsilon", approximation, reference, maximise))


def spacing(approximation, maximise=None) -> float:
    return _p.spacing(_minimised(approximation, maximise, "spacing"))


def coverage(a, b, maximise=None) -> float:
    """C(a, b): the share of b weakly dominated by some point of a."""
    return _p.coverage(_minimised(a, maximise, "coverage: A"),
                       _minimised(b, maximise, "coverage: B"))


def front_points(front, feasible_only=True):
    """(points, maximise) of a read_front DataFrame: its objective columns in natural units and
    their directions; infeasible rows left out unless feasible_only is False (they never enter a
    front, as in `ssmc pareto hv`)."""
    directions = front.attrs["directions"]
    rows = front[front["feasible"]] if feasible_only else front
    names = list(directions)
    return rows[names].to_numpy(dtype=np.float64), [directions[n] == "max" for n in names]


def confidence_half_width_95(std: float, n: int) -> float:
    """Half-width of the 95 % Student-t interval of a mean of n values of sample standard
    deviation `std` (NaN for n < 2), as `ssmc report` gives it."""
    return _p.confidence_half_width_95(float(std), int(n))


def mean_interval(values) -> tuple:
    """(mean, half-width) of the 95 % Student-t interval of `values`, the report's, over the
    values that are not None or NaN: (NaN, NaN) without one, (mean, NaN) with one."""
    v = np.array([np.nan if x is None else x for x in np.asarray(values, dtype=object).ravel()],
                 dtype=np.float64)
    _, mean, half = _p.mean_interval_95(v)
    return mean, half
