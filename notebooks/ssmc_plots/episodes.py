"""Figures of the secrecy-episode study: the per-slot secrecy rate against the theoretical optimum,
and the UAV-assisted solvers against the non-UAV approach per realisation."""
from __future__ import annotations

import numpy as np

from .store import Study
from .style import SINGLE_COLUMN_IN, F1_LABEL, _legend, _line, _planned, colour, plt
from .summaries import band


def secrecy_vs_optimum_figure(study: Study):
    """Per-slot secrecy rate over the episode, median over seeds with the interquartile band,
    every UAV solver against the theoretical optimum (Alice unjammed, Eve at exactly I_0)."""
    curves = study.curves("secrecy_per_slot")
    if curves.empty:
        return None
    fig, ax = plt.subplots(figsize=(SINGLE_COLUMN_IN, 2.4))
    for solver in study.solvers():
        if solver == "non_uav":
            continue
        b = band(curves[curves.solver == solver], "x", "y")
        style = dict(ls="--", lw=1.2) if solver == "optimal" else dict(ls=_line(solver))
        ax.plot(b.x, b["mid"], color=colour(solver), label=solver, **style)
        ax.fill_between(b.x, b.lo, b.hi, color=colour(solver), alpha=0.15, lw=0)
    ax.set_xlabel("time slot $t$")
    ax.set_ylabel("secrecy rate (bit/s/Hz)")
    ax.set_ylim(bottom=0)
    _legend(ax, ncol=2)
    fig.tight_layout()
    return fig


def uav_vs_non_uav_figure(study: Study):
    """Episode mean secrecy rate per realisation (seed): UAV-assisted solvers against non-UAV."""
    t = study.table()
    if "f1_secrecy_bps_hz" not in t:
        return None
    solvers = [s for s in study.solvers() if s != "optimal"]
    seeds = sorted(t.seed.unique())
    fig, ax = plt.subplots(figsize=(SINGLE_COLUMN_IN, 2.4))
    width = 0.8 / max(1, len(solvers))
    for j, solver in enumerate(solvers):
        d = t[t.solver == solver].set_index("seed").reindex(seeds)
        ax.bar(np.arange(len(seeds)) + (j - (len(solvers) - 1) / 2) * width,
               d.f1_secrecy_bps_hz, width, color=colour(solver),
               hatch="////" if _planned(solver) else None, edgecolor="white" if _planned(solver) else None,
               label="non-UAV" if solver == "non_uav" else f"UAV: {solver}")
    ax.set_xticks(np.arange(len(seeds)), [str(s) for s in seeds])
    ax.set_xlabel("realisation (seed)")
    ax.set_ylabel(F1_LABEL)
    _legend(ax, ncol=2)
    fig.tight_layout()
    return fig
