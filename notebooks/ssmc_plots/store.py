"""The result store as the figures read it: one study's finished runs, their metrics, curves,
evaluations, fronts and trajectories, through ssmc.read_results (the C++ ResultStore owns every
query of the schema and the store's checks; docs/python.md lists the tables).

A study missing from the database is not an error of the notebook: `Store.study` prints one
message naming the study and the sweep command that produces it, and returns None.
"""
from __future__ import annotations

import json
import os
import tomllib
from dataclasses import dataclass, field
from io import StringIO

import pandas as pd

import ssmc

from .style import KIND_ORDER, use_paper_style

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

    def _read(self, table: str, **filters) -> pd.DataFrame:
        """A table of the experiment's finished runs' results."""
        return self.store.read(table, experiment=self.experiment, status="done", **filters)

    def _with_runs(self, df: pd.DataFrame) -> pd.DataFrame:
        return df.merge(self.runs[["run_key", "solver", "kind", "seed", "grid"]], on="run_key")

    def curves(self, curve: str | None = None) -> pd.DataFrame:
        """Curve points joined with their run: run_key, solver, seed, grid, curve, x_name, x, y."""
        df = self._read("curves", **({} if curve is None else {"curve": curve}))
        return self._with_runs(df[["run_key", "curve", "x_name", "idx", "x", "y"]])

    def evaluations(self) -> pd.DataFrame:
        return self._with_runs(self._read("evaluations"))

    def fronts(self) -> pd.DataFrame:
        df = self._read("fronts")
        return self._with_runs(df[["run_key", "idx", "f1_secrecy_bps_hz", "f2_energy_j", "feasible"]])

    def trajectory(self, run_key: str) -> pd.DataFrame | None:
        rows = self.store.read("trajectories", run_key=run_key)
        if rows.empty:
            return None
        return pd.read_csv(StringIO(rows.csv.iloc[0]))

    def scenario(self, parameters_hash: str | None = None) -> dict:
        """The scenario of a grid point (the first one by default) as a TOML dict."""
        filters = {} if parameters_hash is None else {"parameters_hash": parameters_hash}
        cells = self.store.read("cells", experiment=self.experiment, **filters)
        return tomllib.loads(cells.scenario.iloc[0]) if len(cells) else {}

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
    """A read-only view of one result database, opened once (ssmc.open_results)."""

    def __init__(self, path: str | os.PathLike):
        self.path = str(path)
        try:
            self.results = ssmc.open_results(self.path)
        except ValueError as e:  # missing, not SQLite, not ours, newer, damaged: the store's words
            raise StoreError(str(e)) from None

    def read(self, table: str, **filters) -> pd.DataFrame:
        """ssmc.read_results of this store."""
        return ssmc.read_results(self.results, table, **filters)

    def experiments(self) -> pd.DataFrame:
        """experiment, study, variant, run_count and its finished runs (done), by experiment."""
        experiments = self.read("experiments")[["experiment", "study", "variant", "run_count"]]
        done = self.read("runs", status="done").groupby("experiment").size()
        return experiments.assign(
            done=experiments.experiment.map(done).fillna(0).astype("int64"))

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
        runs = self.read("runs", experiment=experiment, status="done")[
            ["run_key", "solver", "kind", "name", "seed", "parameters_hash"]]
        runs["seed"] = runs.seed.astype("int64")
        cells = self.read("cells", experiment=experiment)[["parameters_hash", "parameters"]]
        runs = runs.merge(cells, on="parameters_hash")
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
        metrics = self.read("metrics", experiment=experiment, status="done")
        metrics = metrics[metrics.run_key.isin(runs.run_key)]
        metrics = (metrics.pivot(index="run_key", columns="name", values="value").reset_index()
                   if len(metrics) else pd.DataFrame({"run_key": runs.run_key}))
        description = self.read("experiments", experiment=experiment).description.iloc[0]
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
