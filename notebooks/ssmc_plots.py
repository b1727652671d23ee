"""Figures of the ssmc result store (docs/notebooks.md).

Reads the SQLite database written by `ssmc sweep` directly (schema: experiments/src/result_store.cpp,
docs/experiments.md) with sqlite3 + pandas and draws every study's figures with matplotlib, sized
for a two-column paper (3.5 in single column, 7.16 in double column; IEEEtran), saved as PNG
(300 dpi) and PDF. One colour per solver in every figure (SOLVER_COLOURS); legends name solvers
exactly as the `ssmc report` tables do (the `runs.solver` column).

A study missing from the database is not an error of the notebook: `Store.study` prints one
message naming the study and the sweep command that produces it, and returns None.
"""
from __future__ import annotations

import json
import math
import os
import pathlib
import sqlite3
import sys
import tomllib
from dataclasses import dataclass, field

import matplotlib
import numpy as np
import pandas as pd

# A notebook kernel keeps its inline backend (figures appear in the HTML report); anything else
# draws off-screen.
if "ipykernel" not in sys.modules:
    matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
from scipy import stats  # noqa: E402

# Result store identity (experiments/include/ssmc/experiments/result_store.hpp).
APPLICATION_ID = 0x53534D43
SCHEMA_VERSION = "1"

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


READING_KEY = "jamming.alice_cancels"
READINGS = ("printed", "alice_cancels")


def reading() -> str:
    """The reading of the jamming at Alice the figures show: SSMC_READING=printed (the default:
    the UAV's jamming reaches Alice as printed) or alice_cancels (Alice removes it)."""
    value = os.environ.get("SSMC_READING", "printed")
    if value not in READINGS:
        raise ValueError(f"SSMC_READING={value!r}: expected one of {', '.join(READINGS)}")
    return value


def sweep_command(study: str, database: str) -> str:
    return f"ssmc sweep experiments/studies/{study}.toml --quick --db {database}"


class StoreError(Exception):
    """A file that is not an ssmc result store; the message says why."""


@dataclass
class Study:
    """The finished runs of one experiment (`name`, `name:paper` or `name:quick`) of the store."""

    store: "Store"
    name: str
    experiment: str
    description: str
    runs: pd.DataFrame       # run_key, solver, kind, name, seed, parameters_hash, grid, + parameters
    metrics: pd.DataFrame    # one row per run, one column per metric name
    grid_keys: list = field(default_factory=list)

    def _query(self, sql: str) -> pd.DataFrame:
        return pd.read_sql_query(sql, self.store.connection, params=(self.experiment,))

    def curves(self, curve: str | None = None) -> pd.DataFrame:
        """Curve points joined with their run: run_key, solver, seed, grid, curve, x_name, x, y."""
        df = self._query(
            "SELECT c.run_key, c.curve, c.x_name, c.idx, c.x, c.y FROM curves c JOIN runs r "
            "USING (run_key) WHERE r.experiment = ? AND r.status = 'done' ORDER BY c.run_key, "
            "c.curve, c.idx")
        if curve is not None:
            df = df[df.curve == curve]
        return df.merge(self.runs[["run_key", "solver", "kind", "seed", "grid"]], on="run_key")

    def evaluations(self) -> pd.DataFrame:
        df = self._query(
            "SELECT e.run_key, e.idx, e.episode, e.step, e.f1_secrecy_bps_hz, e.f2_energy_j FROM "
            "evaluations e JOIN runs r USING (run_key) WHERE r.experiment = ? AND "
            "r.status = 'done' ORDER BY e.run_key, e.idx")
        return df.merge(self.runs[["run_key", "solver", "kind", "seed", "grid"]], on="run_key")

    def fronts(self) -> pd.DataFrame:
        df = self._query(
            "SELECT f.run_key, f.idx, f.f1_secrecy_bps_hz, f.f2_energy_j, f.feasible FROM fronts f "
            "JOIN runs r USING (run_key) WHERE r.experiment = ? AND r.status = 'done' "
            "ORDER BY f.run_key, f.idx")
        return df.merge(self.runs[["run_key", "solver", "kind", "seed", "grid"]], on="run_key")

    def trajectory(self, run_key: str) -> pd.DataFrame | None:
        row = self.store.connection.execute(
            "SELECT csv FROM trajectories WHERE run_key = ?", (run_key,)).fetchone()
        if row is None:
            return None
        from io import StringIO
        return pd.read_csv(StringIO(row[0]))

    def scenario(self, parameters_hash: str | None = None) -> dict:
        """The scenario of a grid point (the first one by default) as a TOML dict."""
        sql = "SELECT scenario FROM cells WHERE experiment = ?"
        args: tuple = (self.experiment,)
        if parameters_hash is not None:
            sql += " AND parameters_hash = ?"
            args += (parameters_hash,)
        row = self.store.connection.execute(sql, args).fetchone()
        return tomllib.loads(row[0]) if row else {}

    def solvers(self, kinds=None) -> list:
        """Solvers in the report's order (kind, then name)."""
        runs = self.runs if kinds is None else self.runs[self.runs.kind.isin(kinds)]
        order = runs.drop_duplicates("solver").copy()
        order["k"] = order.kind.map(KIND_ORDER).fillna(9)
        return list(order.sort_values(["k", "solver"]).solver)

    def table(self) -> pd.DataFrame:
        """Runs with their metrics, one row per run."""
        return self.runs.merge(self.metrics, on="run_key", how="left")


class Store:
    """A read-only view of one result database."""

    def __init__(self, path: str | os.PathLike):
        self.path = str(path)
        if not os.path.isfile(self.path):
            raise StoreError(f"{self.path}: no such result database; create one with "
                             f"`ssmc sweep experiments/studies/<study>.toml --quick --db {self.path}`")
        with open(self.path, "rb") as f:
            if f.read(16) != b"SQLite format 3\x00":
                raise StoreError(f"{self.path}: not an SQLite database")
        self.connection = sqlite3.connect(f"file:{self.path}?mode=ro", uri=True)
        app = self.connection.execute("PRAGMA application_id").fetchone()[0]
        if app != APPLICATION_ID:
            raise StoreError(f"{self.path}: an SQLite database, but not an ssmc result store "
                             f"(application_id {app:#x})")
        version = self.connection.execute(
            "SELECT value FROM meta WHERE key = 'schema_version'").fetchone()
        if version is None or version[0] != SCHEMA_VERSION:
            raise StoreError(f"{self.path}: result store schema version "
                             f"{version[0] if version else 'missing'}; these notebooks read "
                             f"version {SCHEMA_VERSION}")

    def experiments(self) -> pd.DataFrame:
        return pd.read_sql_query(
            "SELECT e.experiment, e.study, e.variant, e.run_count, (SELECT COUNT(*) FROM runs r "
            "WHERE r.experiment = e.experiment AND r.status = 'done') AS done FROM experiments e "
            "ORDER BY e.experiment", self.connection)

    def study(self, name: str, quiet: bool = False) -> Study | None:
        """The study's paper variant when it has finished runs, else its full variant, else its
        quick variant; None, with one printed message naming the sweep command, when none has
        any."""
        experiments = self.experiments()
        chosen = None
        for experiment in (f"{name}:paper", name, f"{name}:quick"):
            row = experiments[experiments.experiment == experiment]
            if len(row) and int(row.done.iloc[0]) > 0:
                chosen = row.iloc[0]
                break
        if chosen is None:
            if not quiet:
                known = experiments[experiments.study == name]
                why = ("is not in" if known.empty else "has no finished runs in")
                print(f"Study '{name}' {why} {self.path}: nothing to draw. Produce it with\n"
                      f"    {sweep_command(name, self.path)}\n"
                      f"(--variant paper instead of --quick for the reproduction's budget), then run this "
                      f"notebook again.")
            return None
        experiment = chosen.experiment
        runs = pd.read_sql_query(
            "SELECT r.run_key, r.solver, r.kind, r.name, r.seed, r.parameters_hash, c.parameters "
            "FROM runs r JOIN cells c ON c.experiment = r.experiment AND c.parameters_hash = "
            "r.parameters_hash WHERE r.experiment = ? AND r.status = 'done'", self.connection,
            params=(experiment,))
        parameters = runs.parameters.map(json.loads)
        # One reading of the jamming at Alice per figure (docs/reproduction.md): the paper variant
        # runs both as a grid axis; SSMC_READING picks one and the axis leaves the grid labels.
        wanted = reading()
        has_axis = parameters.map(lambda p: READING_KEY in p)
        if has_axis.any():
            keep = parameters.map(lambda p: p.get(READING_KEY) == (wanted == "alice_cancels"))
            runs, parameters = runs[keep].reset_index(drop=True), parameters[keep].reset_index(drop=True)
            parameters = parameters.map(lambda p: {k: v for k, v in p.items() if k != READING_KEY})
        elif wanted != "printed":
            if not quiet:
                print(f"Study '{name}' ({experiment}) was run under one reading only (as printed); "
                      f"SSMC_READING={wanted} needs its paper variant, which runs both.")
            return None
        if runs.empty:
            if not quiet:
                print(f"Study '{name}' ({experiment}) has no finished runs under the {wanted} "
                      f"reading yet: nothing to draw.")
            return None
        grid_keys = sorted({k for p in parameters for k in p})
        for key in grid_keys:
            runs[key] = parameters.map(lambda p, k=key: p.get(k))
        runs["grid"] = parameters.map(
            lambda p: ",".join(f"{k}={v}" for k, v in p.items()) if p else "default")
        runs = runs.drop(columns="parameters")
        metrics = pd.read_sql_query(
            "SELECT m.run_key, m.name, m.value FROM metrics m JOIN runs r USING (run_key) WHERE "
            "r.experiment = ? AND r.status = 'done'", self.connection, params=(experiment,))
        metrics = metrics[metrics.run_key.isin(runs.run_key)]
        metrics = (metrics.pivot(index="run_key", columns="name", values="value").reset_index()
                   if len(metrics) else pd.DataFrame({"run_key": runs.run_key}))
        description = self.connection.execute(
            "SELECT description FROM experiments WHERE experiment = ?", (experiment,)).fetchone()[0]
        print(f"{experiment}: {len(runs)} finished runs, {runs.solver.nunique()} solvers, "
              f"{runs.seed.nunique()} seeds, {runs.grid.nunique()} grid points (from {self.path})")
        return Study(self, name, experiment, description or "", runs, metrics, grid_keys)


def open_study(name: str, database: str | None = None) -> Study | None:
    """The notebooks' entry: the database from $SSMC_DB (default results.db)."""
    database = database or os.environ.get("SSMC_DB", "results.db")
    use_paper_style()
    try:
        return Store(database).study(name)
    except StoreError as e:
        print(f"Study '{name}': {e}. Produce it with\n    {sweep_command(name, database)}")
        return None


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


# --- statistics -----------------------------------------------------------------------------

def mean_ci(values) -> tuple:
    """Mean and half-width of the 95 % Student-t interval (as the report tables; NaN for n < 2)."""
    v = np.asarray([x for x in values if x is not None and not math.isnan(x)], dtype=float)
    if len(v) == 0:
        return math.nan, math.nan
    if len(v) < 2:
        return float(v.mean()), math.nan
    half = stats.t.ppf(0.975, len(v) - 1) * v.std(ddof=1) / math.sqrt(len(v))
    return float(v.mean()), float(half)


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
    """Non-dominated rows of (f1 maximised, f2 minimised) points, sorted by f2."""
    if len(points) == 0:
        return points.reshape(0, 2)
    p = points[np.lexsort((-points[:, 0], points[:, 1]))]  # f2 ascending, f1 descending
    keep, best_f1 = [], -math.inf
    for row in p:
        if row[0] > best_f1:
            keep.append(row)
            best_f1 = row[0]
    return np.array(keep)


def hypervolume_frame(fronts: list) -> tuple:
    """Ideal and nadir (minimisation form: -f1, f2) over the union of the runs' feasible
    non-dominated sets (pareto::Normalisation::of_union over each run's front, as compare.cpp)."""
    sets = [nondominated(f) for f in fronts if len(f)]
    m = np.concatenate(sets)
    m = np.column_stack([-m[:, 0], m[:, 1]])
    return m.min(axis=0), m.max(axis=0)


def hypervolume(points: np.ndarray, ideal: np.ndarray, nadir: np.ndarray) -> float:
    """2-D hypervolume of feasible (f1, f2) points, normalised by the union's ideal and nadir,
    reference (1 + 0.1, 1 + 0.1) (docs/pareto.md, policy 1). An objective with zero range is
    only shifted."""
    if len(points) == 0:
        return 0.0
    span = np.where(nadir - ideal > 0, nadir - ideal, 1.0)
    m = (np.column_stack([-points[:, 0], points[:, 1]]) - ideal) / span
    ref = 1.0 + HV_OFFSET
    m = m[(m[:, 0] <= ref) & (m[:, 1] <= ref)]
    if len(m) == 0:
        return 0.0
    m = m[np.lexsort((m[:, 1], m[:, 0]))]
    hv, best_y = 0.0, ref
    for x, y in m:
        if y < best_y:
            hv += (ref - x) * (best_y - y)
            best_y = y
    return float(hv)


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


# --- figures --------------------------------------------------------------------------------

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
    """2-D hypervolume of (f1, f2) points against (0 bit/s/Hz, f2_reference), as report.cpp."""
    p = nondominated(points)
    p = p[(p[:, 0] > 0) & (p[:, 1] < f2_reference)] if len(p) else p
    hv, best_f1 = 0.0, 0.0
    # Non-dominated and by f2 ascending, f1 rises too: the slice f1 in [best_f1, f1] is covered
    # from f2 up to the reference.
    for f1, f2 in sorted(p.tolist(), key=lambda r: r[1]):
        if f1 > best_f1:
            hv += (f1 - best_f1) * (f2_reference - f2)
            best_f1 = f1
    return hv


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
