"""Figures of the algorithm comparison study: median f1 and f2 per solver, the learners' training
curves, the fronts on one realisation with their hypervolume shares, and the hypervolume shares
across seeds."""
from __future__ import annotations

import matplotlib.ticker
import numpy as np
import pandas as pd

from .store import Study
from .style import (DOUBLE_COLUMN_IN, F1_LABEL, F2_LABEL, HV_OFFSET, REFERENCE_SOLVERS,
                    SINGLE_COLUMN_IN, SOLVER_COLOURS, _face, _legend, _line, _marker, _planned,
                    colour, display, plt)
from .summaries import (band, clairvoyant_front, clairvoyant_runs, nondominated, run_hv_shares,
                        run_hypervolumes)


def reward_curves(study: Study) -> pd.DataFrame:
    """Learning curves per episode of the deep-RL runs: the scalarised return on the fixed
    evaluation seeds (`evaluation_return`, written by the drl cell kind every `evaluation_every`
    episodes), else the training episodes' return (`training_return`), else any curve over
    episodes; the evaluations' secrecy rate when a run stored no such curve."""
    curves = study.curves()
    curves = curves[curves.x_name == "episode"]
    if len(curves):
        for preferred in ("evaluation_return", "training_return"):
            if (curves.curve == preferred).any():
                curves = curves[curves.curve == preferred]
                break
        else:
            first = curves.groupby("run_key").curve.transform("min")
            curves = curves[curves.curve == first]
        return curves.rename(columns={"x": "episode", "y": "value"}).assign(
            quantity=curves.curve.iloc[0])
    ev = study.evaluations()
    return ev.rename(columns={"f1_secrecy_bps_hz": "value"}).assign(quantity="evaluation f1")


def _quantity_label(quantity: str) -> str:
    if quantity == "evaluation f1":
        return "evaluation secrecy rate (bit/s/Hz)"
    if quantity == "evaluation_return":
        return "evaluation return (scalarised)"
    if quantity == "training_return":
        return "training return (scalarised)"
    return "average reward" if "reward" in quantity else quantity.replace("_", " ")


def _return_axis(ax) -> None:
    """Returns span the penalised episodes (thousands below zero) and the good ones (tens): a
    symmetric-log axis, linear within +-10, keeps both readable. Decided on what is drawn (the
    median and interquartile bands set the limits), not on single outlying episodes: a band that
    stays within tens keeps a linear axis with readable ticks."""
    lo, _ = ax.get_ylim()
    if lo < -100:
        ax.set_yscale("symlog", linthresh=10)
        ax.yaxis.set_major_locator(
            matplotlib.ticker.SymmetricalLogLocator(base=10, linthresh=10, subs=[1, 2, 5]))
        ax.yaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:g}"))


def _bars(ax, t: pd.DataFrame, solvers: list, metric: str):
    """Median per solver with interquartile error bars; a solver without a value (an offline
    solver with no feasible point) keeps its place, marked "no feasible point"."""
    mids, lo, hi = [], [], []
    for s in solvers:
        v = t[t.solver == s][metric].dropna().to_numpy(dtype=float)
        if len(v) == 0:
            mids.append(np.nan)
            lo.append(0.0)
            hi.append(0.0)
            continue
        q1, med, q3 = np.percentile(v, [25, 50, 75])
        mids.append(med)
        lo.append(med - q1)
        hi.append(q3 - med)
    x = np.arange(len(solvers))
    heights = np.nan_to_num(np.asarray(mids, dtype=float))
    ax.bar(x, heights, yerr=[lo, hi], capsize=2, color=[_face(s) for s in solvers],
           edgecolor=[colour(s) for s in solvers], error_kw={"lw": 0.6, "capthick": 0.6})
    for k, m in enumerate(mids):
        if np.isnan(m):
            ax.text(x[k], 0.0, "no feasible point", rotation=90, ha="center", va="bottom",
                    fontsize=5.5, color="#444444")
    ax.set_xticks(x, [display(s) for s in solvers], rotation=60, ha="right")
    ax.grid(axis="x", visible=False)


def comparison_bars_figure(study: Study):
    """Paper fig:number_value: median f1 and f2 per solver, error bars the interquartile range
    over seeds (as the report tables); every solver keeps its place."""
    t = study.table()
    if "f1_secrecy_bps_hz" not in t:
        return None
    solvers = study.solvers()
    with_energy = [s for s in solvers if s not in REFERENCE_SOLVERS]
    fig, (a, b) = plt.subplots(1, 2, figsize=(DOUBLE_COLUMN_IN, 2.5))
    _bars(a, t, solvers, "f1_secrecy_bps_hz")
    a.set_ylabel("$f_1$ (bit/s/Hz)")
    a.set_title("(a) secrecy rate")
    if with_energy:
        _bars(b, t, with_energy, "f2_energy_j")
    b.set_ylabel("$f_2$ (J/slot)")
    b.set_title("(b) UAV energy")
    fig.tight_layout()
    return fig


def convergence_figure(study: Study):
    """Paper fig:reward: training curves of every learning algorithm, median over seeds with the
    interquartile band."""
    data = reward_curves(study)
    if data.empty:
        return None
    fig, ax = plt.subplots(figsize=(SINGLE_COLUMN_IN, 2.4))
    for solver in study.solvers(kinds=["drl"]):
        d = data[data.solver == solver]
        if d.empty:
            continue
        b = band(d, "episode", "value")
        ax.plot(b.episode, b["mid"], color=colour(solver), label=solver, ls=_line(solver))
        ax.fill_between(b.episode, b.lo, b.hi, color=colour(solver), alpha=0.2, lw=0)
    ax.set_xlabel("training episode")
    if data.quantity.iloc[0].endswith("return"):
        _return_axis(ax)
    ax.set_ylabel(_quantity_label(data.quantity.iloc[0]))
    _legend(ax, ncol=3)
    fig.tight_layout()
    return fig


def pareto_fronts_figure(study: Study, seed=None, grid=None):
    """Fronts of every solver on one realisation (seed, grid point), the clairvoyant front, and
    each run's share of the clairvoyant hypervolume in the legend (outside the data). A solver
    without a feasible point is named as such."""
    fronts = study.fronts()
    if fronts.empty:
        return None
    grid = grid or sorted(fronts.grid.unique())[0]
    seed = seed if seed is not None else int(fronts.seed.min())
    shares = run_hv_shares(study)
    shares = shares[(shares.grid == grid) & (shares.seed == seed)].set_index("solver").hv_share
    one = fronts[(fronts.grid == grid) & (fronts.seed == seed)]
    fig, ax = plt.subplots(figsize=(DOUBLE_COLUMN_IN * 0.75, 3.0))
    for solver in study.solvers():
        if solver in REFERENCE_SOLVERS:
            continue
        d = one[(one.solver == solver) & (one.feasible == 1)]
        if solver not in set(one.solver):
            continue
        share = f", HV {shares[solver]:.0%}" if solver in shares.index else ""
        pts = nondominated(d[["f1_secrecy_bps_hz", "f2_energy_j"]].to_numpy())
        if len(pts) == 0:
            ax.plot([], [], color=colour(solver), marker="x", ls="none",
                    label=f"{display(solver)}: no feasible point")
            continue
        style = ("--" if _planned(solver) else "-") if len(pts) > 1 else "none"
        ax.plot(pts[:, 1], pts[:, 0], color=colour(solver), marker=_marker(solver),
                mfc=_face(solver), ms=3.5, ls=style, lw=0.8, label=f"{display(solver)}{share}")
    cv = clairvoyant_front(one, clairvoyant_runs(study))
    if not len(cv):
        ax.plot([], [], color=SOLVER_COLOURS["clairvoyant"], ls="--",
                label="clairvoyant front (no clairvoyant run with a feasible point)")
    else:
        ax.step(cv[:, 1], cv[:, 0], where="post", color=SOLVER_COLOURS["clairvoyant"], lw=1.4,
                ls=":", label="clairvoyant front (HV 100%)", zorder=0)
    reference = study.table()
    optimum = reference[(reference.solver == "optimal") & (reference.seed == seed) &
                        (reference.grid == grid)]
    if len(optimum) and "f1_secrecy_bps_hz" in optimum:
        ax.axhline(optimum.f1_secrecy_bps_hz.iloc[0], color=colour("optimal"), lw=0.6, ls=":",
                   label="theoretical optimum $f_1$")
    ax.set_xlabel(F2_LABEL)
    ax.set_ylabel(F1_LABEL)
    ax.set_title(f"realisation: seed {seed}" + ("" if grid == "default" else f", {grid}"))
    handles, labels = ax.get_legend_handles_labels()
    if handles:
        ax.legend(fontsize=5.5, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0)
    fig.tight_layout()
    return fig


def hypervolume_box_figure(study: Study):
    """Share of the clairvoyant front's hypervolume of every front-producing solver across seeds
    (the normalised hypervolume of the report's pareto comparison where the study has no
    clairvoyant run)."""
    hv = run_hv_shares(study)
    column, ylabel = "hv_share", "HV share of clairvoyant"
    if hv.empty:
        hv = run_hypervolumes(study)
        column, ylabel = "hypervolume", f"normalised hypervolume (union nadir + {HV_OFFSET})"
    if hv.empty:
        return None
    order = [s for s in study.solvers() if s in set(hv.solver)]
    fig, ax = plt.subplots(figsize=(DOUBLE_COLUMN_IN, 2.3))
    data = [hv[hv.solver == s][column].to_numpy() for s in order]
    box = ax.boxplot(data, patch_artist=True, widths=0.6, medianprops={"color": "black", "lw": 0.8},
                     flierprops={"ms": 2})
    for patch, s in zip(box["boxes"], order):
        patch.set_facecolor(_face(s))
        patch.set_edgecolor(colour(s))
        patch.set_alpha(0.8)
    for k, values in enumerate(data):
        ax.plot(np.full(len(values), k + 1.0), values, "k.", ms=2)
        if len(values) and np.all(values == 0):
            ax.text(k + 1, 0.02, "no feasible point", rotation=90, ha="center", va="bottom",
                    fontsize=5.5, color="#444444")
    ax.set_xticks(np.arange(1, len(order) + 1), [display(s) for s in order], rotation=60,
                  ha="right")
    ax.grid(axis="x", visible=False)
    ax.set_ylabel(ylabel)
    n = hv.seed.nunique()
    ax.set_title(f"across {n} seed{'s' if n != 1 else ''}")
    fig.tight_layout()
    return fig
