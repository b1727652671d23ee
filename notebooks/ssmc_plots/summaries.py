"""What the figures summarise: medians and intervals over seeds, non-dominated sets and
hypervolumes. Every interval, non-dominated filter and hypervolume is the C++ one of ssmc.pareto
(the pareto library `ssmc report` uses), so the figures and the report tables cannot drift apart.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

import ssmc

from .store import Study
from .style import CLAIRVOYANT_SOURCES, HV_OFFSET

# (f1 secrecy rate, f2 energy): f1 maximised, f2 minimised.
_F1_F2 = [True, False]


# --- statistics -----------------------------------------------------------------------------

def mean_ci(values) -> tuple:
    """Mean and half-width of the 95 % Student-t interval (the report tables'; NaN for n < 2)."""
    return ssmc.pareto.mean_interval(values)


def band(df: pd.DataFrame, x: str, y: str) -> pd.DataFrame:
    """Per x: median of y over runs and its interquartile range (lo, hi). Unlike a mean +- t
    interval, the band stays inside the range of the values (a secrecy rate or an energy never
    gets an error bar below zero)."""
    rows = []
    for xv, g in df.groupby(x):
        v = g[y].dropna().to_numpy(dtype=float)
        if len(v) == 0:
            continue
        q1, med, q3 = np.percentile(v, [25, 50, 75])
        rows.append((xv, med, q1, q3, len(v)))
    return pd.DataFrame(rows, columns=[x, "mid", "lo", "hi", "n"])


# --- Pareto helpers (docs/pareto.md) --------------------------------------------------------

def nondominated(points: np.ndarray) -> np.ndarray:
    """The distinct non-dominated rows of finite (f1 maximised, f2 minimised) points, by f2
    ascending (so f1 ascending too)."""
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    points = points[np.isfinite(points).all(axis=1)]
    if len(points) == 0:
        return points
    kept = np.unique(points[ssmc.pareto.non_dominated_indices(points, maximise=_F1_F2)], axis=0)
    return kept[np.argsort(kept[:, 1], kind="stable")]


def hypervolume_frame(fronts: list) -> tuple:
    """Ideal and nadir (minimisation form: -f1, f2) over the union of the runs' feasible
    non-dominated sets (pareto::Normalisation::of_union over each run's front, as compare.cpp)."""
    sets = [nondominated(f) for f in fronts if len(f)]
    m = np.concatenate(sets)
    m = np.column_stack([-m[:, 0], m[:, 1]])
    return m.min(axis=0), m.max(axis=0)


def hypervolume(points: np.ndarray, ideal: np.ndarray, nadir: np.ndarray) -> float:
    """Hypervolume of feasible (f1, f2) points, normalised by the union's ideal and nadir,
    reference (1 + 0.1, 1 + 0.1) (docs/pareto.md, policy 1). An objective with zero range is
    only shifted; points beyond the reference add nothing."""
    if len(points) == 0:
        return 0.0
    span = np.where(nadir - ideal > 0, nadir - ideal, 1.0)
    m = (np.column_stack([-points[:, 0], points[:, 1]]) - ideal) / span
    ref = 1.0 + HV_OFFSET
    m = m[(m[:, 0] <= ref) & (m[:, 1] <= ref)]
    if len(m) == 0:
        return 0.0
    return float(ssmc.pareto.hypervolume(m, [ref, ref]))


def run_hypervolumes(study: Study) -> pd.DataFrame:
    """HV of every front-producing run, normalised per grid point by the union of its fronts,
    as `ssmc report` computes it (a run without a feasible point has HV 0)."""
    fronts = study.fronts()
    feasible = fronts[fronts.feasible == 1]
    producing = study.runs[~study.runs.kind.isin(["reference"])]
    rows = []
    for grid, runs in producing.groupby("grid"):
        points = {r.run_key: feasible[feasible.run_key == r.run_key][
            ["f1_secrecy_bps_hz", "f2_energy_j"]].to_numpy() for r in runs.itertuples()}
        if not any(len(p) for p in points.values()):
            continue
        ideal, nadir = hypervolume_frame(list(points.values()))
        for r in runs.itertuples():
            rows.append((r.run_key, r.solver, r.kind, r.seed, grid,
                         hypervolume(nondominated(points[r.run_key]), ideal, nadir)))
    return pd.DataFrame(rows, columns=["run_key", "solver", "kind", "seed", "grid", "hypervolume"])


def clairvoyant_runs(study: Study) -> set:
    """Run keys of the clairvoyant offline runs (metric offline_mode_planned = 0; databases
    written before the offline modes existed: the gradient solvers)."""
    t = study.table()
    offline = t[t.kind == "offline"]
    if "offline_mode_planned" in offline and offline.offline_mode_planned.notna().any():
        return set(offline[offline.offline_mode_planned == 0].run_key)
    return set(offline[offline.solver.isin(CLAIRVOYANT_SOURCES)].run_key)


def clairvoyant_front(fronts: pd.DataFrame, runs: set) -> np.ndarray:
    """Non-dominated union of the clairvoyant runs' feasible points on one realisation."""
    pts = fronts[(fronts.feasible == 1) & fronts.run_key.isin(runs)]
    return nondominated(pts[["f1_secrecy_bps_hz", "f2_energy_j"]].to_numpy())


def _hv_to(points: np.ndarray, f2_reference: float) -> float:
    """Hypervolume of (f1, f2) points against (0 bit/s/Hz, f2_reference), as report.cpp: points
    beyond the reference add nothing."""
    p = nondominated(points)
    p = p[(p[:, 0] > 0) & (p[:, 1] < f2_reference)]
    if len(p) == 0:
        return 0.0
    return float(ssmc.pareto.hypervolume(p, [0.0, f2_reference], maximise=_F1_F2))


def run_hv_shares(study: Study) -> pd.DataFrame:
    """Every front-producing run's hypervolume as a share of the clairvoyant front's on the same
    realisation (`ssmc report`, hv_share.csv); empty when the study has no clairvoyant run."""
    fronts = study.fronts()
    t = study.table()
    clair = clairvoyant_runs(study)
    rows = []
    if "hv_reference_f2_energy_j" not in t:
        return pd.DataFrame(columns=["run_key", "solver", "kind", "seed", "grid", "hv_share"])
    for (grid, seed), runs in t[t.kind != "reference"].groupby(["grid", "seed"]):
        here = fronts[(fronts.grid == grid) & (fronts.seed == seed)]
        ref = float(runs.hv_reference_f2_energy_j.iloc[0])
        bound = _hv_to(clairvoyant_front(here, clair), ref)
        if not bound > 0:
            continue
        for r in runs.itertuples():
            pts = here[(here.run_key == r.run_key) & (here.feasible == 1)][
                ["f1_secrecy_bps_hz", "f2_energy_j"]].to_numpy()
            rows.append((r.run_key, r.solver, r.kind, seed, grid, _hv_to(pts, ref) / bound))
    return pd.DataFrame(rows, columns=["run_key", "solver", "kind", "seed", "grid", "hv_share"])
