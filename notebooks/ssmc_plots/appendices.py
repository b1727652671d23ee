"""Figures of the appendices: two UAVs (A), the scenario in 3-D with the satellite's ground track
(B), constraint violations (C) and decision latency (D)."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from .store import Study
from .style import (DOUBLE_COLUMN_IN, SINGLE_COLUMN_IN, VESSEL_COLOURS, _figure_legend, _legend,
                    _line, colour, plt)


def _count(columns, prefix: str) -> int:
    n = 0
    while f"{prefix}{n}_x_m" in columns:
        n += 1
    return n


def ground_track_km(trajectory: pd.DataFrame, earth_radius_m: float) -> tuple:
    """Sub-satellite point in an azimuthal equidistant map around the scene origin (km north,
    km east). Scene frame: x north, y east, z up, origin on the sea surface (docs/outputs.md)."""
    x, y, z = (trajectory[f"satellite_{c}_m"].to_numpy() for c in "xyz")
    central = np.arctan2(np.hypot(x, y), z + earth_radius_m)
    azimuth = np.arctan2(y, x)
    ground = earth_radius_m * central / 1e3
    return ground * np.cos(azimuth), ground * np.sin(azimuth)


def scenario_figure(study: Study, seed=None):
    """Appendix B: the indicative scenario in 3-D (every solver's UAV trajectory, Alice's and
    Eve's tracks) beside the serving satellite's ground track."""
    runs = study.runs[~study.runs.kind.isin(["reference"])]
    if runs.empty:
        return None
    seed = seed if seed is not None else int(runs.seed.min())
    runs = runs[runs.seed == seed]
    trajectories = {r.solver: study.trajectory(r.run_key) for r in runs.itertuples()}
    trajectories = {s: t for s, t in trajectories.items() if t is not None}
    if not trajectories:
        return None
    scenario = study.scenario()
    earth_radius_m = float(scenario.get("earth", {}).get("radius_m", 6371e3))
    fig = plt.figure(figsize=(DOUBLE_COLUMN_IN, 3.3))
    gs = fig.add_gridspec(1, 2, width_ratios=[1.3, 1.0], wspace=0.45)
    ax = fig.add_subplot(gs[0], projection="3d")
    reference = None
    for solver in study.solvers():
        t = trajectories.get(solver)
        if t is None:
            continue
        reference = t
        for u in range(_count(t.columns, "uav")):
            ax.plot(t[f"uav{u}_y_m"], t[f"uav{u}_x_m"], t[f"uav{u}_z_m"], color=colour(solver),
                    lw=0.9, ls=_line(solver),
                    label=solver if u == 0 else None)
            ax.scatter([t[f"uav{u}_y_m"].iloc[0]], [t[f"uav{u}_x_m"].iloc[0]],
                       [t[f"uav{u}_z_m"].iloc[0]], color=colour(solver), s=6)
    for who, shades in (("alice", VESSEL_COLOURS["alice"]), ("eve", VESSEL_COLOURS["eve"])):
        for v in range(_count(reference.columns, who)):
            ax.plot(reference[f"{who}{v}_y_m"], reference[f"{who}{v}_x_m"],
                    reference[f"{who}{v}_z_m"], color=shades[v % len(shades)], lw=2.2, alpha=0.7,
                    label=("Alice" if who == "alice" else "Eve") + (f" {v + 1}" if v else ""))
    ax.set_xlabel("east $y$ (m)", labelpad=-4)
    ax.set_ylabel("north $x$ (m)", labelpad=-4)
    ax.set_zlabel("altitude $z$ (m)", labelpad=-4)
    ax.tick_params(pad=-2)
    ax.set_title("(a) vessel and UAV trajectories")
    # Below both panels: inside the 3-D panel, with ten or more solvers, it covered trajectories.
    _figure_legend(fig, ax, max_columns=6, below=True, fontsize=5)
    b = fig.add_subplot(gs[1])
    north, east = ground_track_km(reference, earth_radius_m)
    points = b.scatter(east, north, c=reference.satellite_elevation_deg, s=6, cmap="plasma")
    b.plot(east, north, color="#444444", lw=0.5)
    b.plot([0], [0], marker="*", color="#2ca02c", ms=8, ls="none", label="scene (vessels)")
    b.set_xlabel("ground track east (km)")
    b.set_ylabel("ground track north (km)")
    b.set_title("(b) satellite ground track")
    b.set_aspect("equal", adjustable="datalim")
    fig.colorbar(points, ax=b, label="elevation (deg)", shrink=0.8)
    _legend(b, loc="best")
    return fig


def multi_uav_figure(study: Study, seed=None):
    """Appendix A: top view of both UAVs of every solver with the vessels of one realisation."""
    runs = study.runs[~study.runs.kind.isin(["reference"])]
    if runs.empty:
        return None
    seed = seed if seed is not None else int(runs.seed.min())
    ran = [s for s in study.solvers() if s in set(runs[runs.seed == seed].solver)]
    trajectories = {s: study.trajectory(runs[(runs.solver == s) & (runs.seed == seed)].run_key.iloc[0])
                    for s in ran}
    # An offline run without a feasible point plays no episode, so it stores no trajectory: it is
    # named below the panels rather than left out silently.
    solvers = [s for s in ran if trajectories[s] is not None]
    undrawn = [s for s in ran if trajectories[s] is None]
    if not solvers:
        return None
    n = len(solvers)
    cols = min(4, n)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(DOUBLE_COLUMN_IN, 1.95 * rows + 0.3),
                             squeeze=False, sharex=True, sharey=True)
    markers = ["o", "s", "^", "D"]
    for k, solver in enumerate(solvers):
        ax = axes[k // cols][k % cols]
        t = trajectories[solver]
        for who, shades in (("alice", VESSEL_COLOURS["alice"]), ("eve", VESSEL_COLOURS["eve"])):
            for v in range(_count(t.columns, who)):
                ax.plot(t[f"{who}{v}_y_m"], t[f"{who}{v}_x_m"], color=shades[v % len(shades)],
                        lw=2, alpha=0.6,
                        label=("Alice" if who == "alice" else f"Eve {v + 1}") if k == 0 else None)
        for u in range(_count(t.columns, "uav")):
            ax.plot(t[f"uav{u}_y_m"], t[f"uav{u}_x_m"], color=colour(solver), lw=0.9,
                    marker=markers[u % 4], ms=2, markevery=5)
            if k == 0:  # legend entry in neutral grey: the colour is the solver's
                ax.plot([], [], color="#444444", lw=0.9, marker=markers[u % 4], ms=2,
                        label=f"UAV {u + 1}")
        ax.set_title(solver)
        ax.set_aspect("equal", adjustable="box")
    for k in range(n, rows * cols):
        axes[k // cols][k % cols].set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("east $y$ (m)")
    for row in axes:
        row[0].set_ylabel("north $x$ (m)")
    _figure_legend(fig, axes[0][0])
    fig.tight_layout()
    if undrawn:
        fig.text(0.5, 0.0, f"No feasible point on seed {seed}, so no trajectory: " + ", ".join(undrawn),
                 ha="center", va="top", fontsize=6.5, color="#444444")
    return fig


def constraint_figure(study: Study):
    """Appendix C: share of slots violating C5, C6, C7 and the region, per solver."""
    t = study.table()
    cols = ["c5_violations", "c6_violations", "c7_violations", "out_of_region_slots"]
    if not set(cols + ["slots"]) <= set(t.columns):
        return None
    t = t.dropna(subset=cols)
    solvers = [s for s in study.solvers() if s in set(t.solver)]
    names = ["C5 (battery)", "C6 (Alice interference)", "C7 (Eve interference)", "out of region"]
    fig, ax = plt.subplots(figsize=(DOUBLE_COLUMN_IN, 2.4))
    width = 0.8 / len(cols)
    grey = ["#4d4d4d", "#2ca02c", "#d62728", "#1f77b4"]
    for j, (col, name) in enumerate(zip(cols, names)):
        share = [100.0 * t[t.solver == s][col].sum() / t[t.solver == s].slots.sum()
                 for s in solvers]
        ax.bar(np.arange(len(solvers)) + (j - 1.5) * width, share, width, label=name,
               color=grey[j])
    ax.set_xticks(np.arange(len(solvers)), solvers, rotation=60, ha="right")
    for tick, s in zip(ax.get_xticklabels(), solvers):
        tick.set_color(colour(s))
    ax.grid(axis="x", visible=False)
    ax.set_ylabel("slots violating (%)")
    _legend(ax, ncol=4)
    fig.tight_layout()
    return fig


def latency_figure(study: Study):
    """Appendix D: median decision latency per solver, whiskers up to the mean p95."""
    t = study.table()
    if "latency_median_us" not in t:
        return None
    t = t.dropna(subset=["latency_median_us"])
    solvers = [s for s in study.solvers() if s in set(t.solver)]
    median = [t[t.solver == s].latency_median_us.mean() for s in solvers]
    p95 = [t[t.solver == s].latency_p95_us.mean() for s in solvers]
    fig, ax = plt.subplots(figsize=(SINGLE_COLUMN_IN, 2.4))
    x = np.arange(len(solvers))
    ax.bar(x, median, color=[colour(s) for s in solvers])
    ax.errorbar(x, median, yerr=[np.zeros(len(x)), np.subtract(p95, median)], fmt="none",
                ecolor="black", capsize=2, lw=0.6)
    ax.set_yscale("log")
    ax.set_xticks(x, solvers, rotation=60, ha="right")
    ax.grid(axis="x", visible=False)
    ax.set_ylabel("decision latency (µs)")
    fig.tight_layout()
    return fig
