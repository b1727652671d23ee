"""The figures' look: paper sizes, one colour per solver, labels, legends, and saving a figure.

Sized for a two-column paper (3.5 in single column, 7.16 in double column; IEEEtran), saved as PNG
(300 dpi) and PDF. One colour per solver in every figure (SOLVER_COLOURS); legends name solvers
exactly as the `ssmc report` tables do (the `runs.solver` column).
"""
from __future__ import annotations

import os
import pathlib
import sys

import matplotlib

# A notebook kernel keeps its inline backend (figures appear in the HTML report); anything else
# draws off-screen.
if "ipykernel" not in sys.modules:
    matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SINGLE_COLUMN_IN = 3.5   # IEEEtran \columnwidth
DOUBLE_COLUMN_IN = 7.16  # IEEEtran \textwidth
PNG_DPI = 300

# One colour per solver, the same in every figure. Families share a hue range: references
# black/grey, scripted policies brown/mustard/olive, deep RL warm colours, gradient solvers
# blues, swarm and evolutionary greens/purples. Names are those of the study files' [[solver]]
# entries.
SOLVER_COLOURS = {
    "optimal": "#000000",
    "non_uav": "#7f7f7f",
    "greedy": "#8c564b",
    "hover": "#e6ab02",
    "random": "#bcbd22",
    "transsac": "#d62728",
    "transsac-fixed-weight": "#f4a582",  # the MAB ablation of the comparison study (drawn dashed)
    "sac": "#ff7f0e",
    "td3": "#e377c2",
    "ddpg": "#8e0152",
    "ppo": "#9467bd",
    "ipopt": "#1f77b4",
    "eps-ipopt": "#17becf",
    "nlopt-slsqp": "#aec7e8",
    "nlopt-mma": "#6baed6",
    "nlopt-cobyla": "#08519c",
    "nsga2": "#2ca02c",
    "nspso": "#98df8a",
    "mopso": "#006d2c",
    "mssa": "#c5b0d5",
    "clairvoyant": "#000000",
}
# Vessels (not solvers): Alice greens, Eves reds, one shade per vessel.
VESSEL_COLOURS = {"alice": ["#2ca02c", "#98df8a"], "eve": ["#d62728", "#ff9896"]}
# Solvers that are not a UAV policy: the paper's reference rates (theoretical optimum, no UAV).
REFERENCE_SOLVERS = ("optimal", "non_uav")
# The gradient solvers whose feasible non-dominated union is the clairvoyant front
# (solvers/include/ssmc/solvers/clairvoyant_front.hpp).
CLAIRVOYANT_SOURCES = ("ipopt", "eps-ipopt", "nlopt-slsqp")
# Report order of kinds (experiments/src/report.cpp, kind_order).
KIND_ORDER = {"reference": 0, "policy": 1, "offline": 2, "drl": 3}

# Grid keys of the study files as axis labels with units.
PARAMETER_LABELS = {
    "uav_model.power_max_dbm": "maximum UAV power $P_{\\max}$ (dBm)",
    "radio.interference_limit_dbm": "interference limit $I_0$ (dBm)",
    "learning_rate": "learning rate",
    "hidden_width": "neurons per hidden layer",
    "soft_update": "update rate $\\kappa$",
}
F1_LABEL = "mean secrecy rate $f_1$ (bit/s/Hz)"
F2_LABEL = "mean UAV energy $f_2$ (J/slot)"
HV_OFFSET = 0.1  # docs/pareto.md, reference point policy 1: normalised nadir + 0.1

PAPER_STYLE = {
    "font.size": 8, "axes.labelsize": 8, "axes.titlesize": 8, "legend.fontsize": 6.5,
    "xtick.labelsize": 7, "ytick.labelsize": 7, "lines.linewidth": 1.0, "lines.markersize": 3.5,
    "axes.linewidth": 0.6, "grid.linewidth": 0.4, "grid.alpha": 0.4, "axes.grid": True,
    "legend.frameon": False, "savefig.bbox": "tight", "savefig.pad_inches": 0.02,
    "pdf.fonttype": 42, "figure.dpi": 110,
}


def use_paper_style() -> None:
    plt.rcParams.update(PAPER_STYLE)


def base_name(solver: str) -> str:
    """A solver's label without its grid values: `ipopt[mode=planned]` -> `ipopt`."""
    return solver.split("[", 1)[0]


def colour(solver: str) -> str:
    """The solver's colour; a variant `transsac-lr[...]` or label takes its base algorithm's."""
    base = base_name(solver)
    if base in SOLVER_COLOURS:
        return SOLVER_COLOURS[base]
    for name in sorted(SOLVER_COLOURS, key=len, reverse=True):
        if base.startswith(name):
            return SOLVER_COLOURS[name]
    return "#444444"


def _planned(solver: str) -> bool:
    """An offline solver's planned-mode variant (label `name[mode=planned]`)."""
    return "mode=planned" in solver


def display(solver: str) -> str:
    """A solver's label in figures: the offline mode spelt out, `ipopt (planned)`."""
    return solver.replace("[mode=clairvoyant]", " (clairvoyant)").replace("[mode=planned]",
                                                                            " (planned)")


def _line(solver: str) -> str:
    """Dashed for a variant drawn beside its base in the base's hue (the MAB ablation
    `transsac-fixed-weight` beside TransSAC, a planned offline run beside its clairvoyant one)."""
    return "--" if _planned(solver) or solver == "transsac-fixed-weight" else "-"


def _marker(solver: str) -> str:
    return "s" if _planned(solver) else "o"


def _face(solver: str) -> str:
    """Planned variants are drawn hollow beside their clairvoyant twin of the same colour."""
    return "white" if _planned(solver) else colour(solver)


def figure_dir() -> pathlib.Path:
    out = pathlib.Path(os.environ.get("SSMC_FIGURES", "figures"))
    out.mkdir(parents=True, exist_ok=True)
    return out


def save(fig, name: str, out: pathlib.Path | None = None) -> list:
    """Writes NAME.png (300 dpi) and NAME.pdf; atomically (temporary file, then rename)."""
    out = out or figure_dir()
    written = []
    for ext in ("png", "pdf"):
        path = out / f"{name}.{ext}"
        tmp = out / f".{name}.tmp.{ext}"
        fig.savefig(tmp, dpi=PNG_DPI, format=ext)
        os.replace(tmp, path)
        written.append(path)
    print(f"wrote {', '.join(str(p) for p in written)}")
    return written


def skipped(name: str, why: str) -> None:
    print(f"figure {name} not drawn: {why}")


def _legend(ax, **kw):
    """A legend outside the data: above the axes unless the caller places it."""
    handles, labels = ax.get_legend_handles_labels()
    if handles:
        if "loc" not in kw:
            kw.update(loc="lower center", bbox_to_anchor=(0.5, 1.02), borderaxespad=0)
        ax.legend(**kw)


def _figure_legend(fig, ax, max_columns=None, below=False, **kw):
    """One legend for the whole figure, from `ax`'s entries, outside every panel: above the panels,
    or below them where a 3-D panel leaves no room above."""
    handles, labels = ax.get_legend_handles_labels()
    if handles:
        loc, anchor = ("upper center", (0.5, 0.02)) if below else ("lower center", (0.5, 1.0))
        fig.legend(handles, labels, loc=loc, bbox_to_anchor=anchor,
                   ncol=min(max_columns or len(labels), len(labels)), **kw)


def _grid_value_label(key: str, value) -> str:
    short = {"learning_rate": "LR", "hidden_width": "neurons", "soft_update": "UR"}
    return f"{short.get(key, key)} = {value:g}" if isinstance(value, (int, float)) else f"{value}"
