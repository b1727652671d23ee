"""Figures of the sweep studies: f1 and f2 against the swept P_max or I_0 (fig:compareP,
fig:compareI0), and TransSAC's training curves per hyper-parameter value (fig:compare2)."""
from __future__ import annotations

from .comparison import _quantity_label, _return_axis, reward_curves
from .store import Study
from .style import (DOUBLE_COLUMN_IN, F1_LABEL, F2_LABEL, PARAMETER_LABELS, REFERENCE_SOLVERS,
                    _face, _figure_legend, _grid_value_label, _legend, _marker, _planned,
                    base_name, colour, plt)
from .summaries import band


def hyperparameter_figure(study: Study):
    """Paper fig:compare2: reward curves of TransSAC for LR, neurons and UR, one panel each."""
    data = reward_curves(study)
    if data.empty:
        return None
    axes_keys = [k for k in ("learning_rate", "hidden_width", "soft_update")]
    fig, axes = plt.subplots(1, 3, figsize=(DOUBLE_COLUMN_IN, 2.8), sharey=True)
    labels = "abc"
    for k, (ax, key) in enumerate(zip(axes, axes_keys)):
        runs = study.runs[study.runs.solver.str.contains(f"{key}=", regex=False)]
        values = sorted(runs.solver.unique(), key=lambda s: float(s.split("=")[-1].rstrip("]")))
        cmap = plt.get_cmap("viridis")
        for j, solver in enumerate(values):
            d = data[data.solver == solver]
            if d.empty:
                continue
            b = band(d, "episode", "value")
            c = cmap(j / max(1, len(values) - 1) * 0.9)
            value = float(solver.split("=")[-1].rstrip("]"))
            ax.plot(b.episode, b["mid"], color=c, label=_grid_value_label(key, value))
            ax.fill_between(b.episode, b.lo, b.hi, color=c, alpha=0.2, lw=0)
        ax.set_xlabel("training episode")
        ax.set_title(f"({labels[k]}) {PARAMETER_LABELS[key]}")
        # Below each panel's axis label: the curves fill the panel, and the title is above.
        _legend(ax, loc="upper center", bbox_to_anchor=(0.5, -0.3), ncol=2, borderaxespad=0)
    if data.quantity.iloc[0].endswith("return"):
        _return_axis(axes[0])
    axes[0].set_ylabel(_quantity_label(data.quantity.iloc[0]))
    fig.tight_layout()
    return fig


def not_swept(study: Study) -> list:
    """The comparison study's solvers (same store) that this study has no finished run of: a
    sweep figure names them, so that a method missing from it reads as not run, not as lost."""
    if study.name == "comparison":
        return []
    comparison = study.store.study("comparison", quiet=True)
    if comparison is None:
        return []
    mine = {base_name(s) for s in study.solvers()}
    # One name for a solver's modes, in the comparison's order.
    return [b for b in dict.fromkeys(base_name(s) for s in comparison.solvers()) if b not in mine]


def sweep_figure(study: Study, key: str):
    """Paper fig:compareP / fig:compareI0: median f1 and f2 against the swept value, every solver
    (one without a feasible point is named in the legend, and so are the comparison's solvers
    that the sweep did not run), interquartile error bars over seeds."""
    t = study.table()
    if key not in t or "f1_secrecy_bps_hz" not in t:
        return None
    fig, (a, b) = plt.subplots(1, 2, figsize=(DOUBLE_COLUMN_IN, 2.5))
    for solver in study.solvers():
        d = t[t.solver == solver]
        if "f1_secrecy_bps_hz" not in d or d["f1_secrecy_bps_hz"].isna().all():
            a.plot([], [], color=colour(solver), marker="x", ls="none",
                   label=f"{solver} (no feasible point)")
            continue
        for ax, metric in ((a, "f1_secrecy_bps_hz"), (b, "f2_energy_j")):
            if metric not in d or d[metric].isna().all():
                continue
            bb = band(d.dropna(subset=[metric]), key, metric)
            ax.errorbar(bb[key], bb["mid"], yerr=[bb["mid"] - bb.lo, bb.hi - bb["mid"]],
                        color=colour(solver), marker=_marker(solver), mfc=_face(solver),
                        capsize=2, label=solver,
                        ls="--" if solver in REFERENCE_SOLVERS or _planned(solver) else "-")
    a.set_ylabel(F1_LABEL)
    b.set_ylabel(F2_LABEL)
    for ax, title in ((a, "(a) secrecy rate"), (b, "(b) UAV energy")):
        ax.set_xlabel(PARAMETER_LABELS.get(key, key))
        ax.set_title(title)
        ax.set_xticks(sorted(t[key].dropna().unique()))
    _figure_legend(fig, a, max_columns=7)
    fig.tight_layout()
    absent = not_swept(study)
    if absent:
        fig.text(0.5, 0.0, "Not run in this sweep (the comparison study has them): " + ", ".join(absent),
                 ha="center", va="top", fontsize=6.5, color="#444444")
    return fig
