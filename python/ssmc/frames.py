"""Fronts, solver runs and result stores as tidy pandas DataFrames (docs/python.md). pandas is
imported on first use: it takes longer to import than the rest of ssmc together."""
import json
import os

from . import _core


def _pandas():
    import pandas
    return pandas

_FIXED = ("solver", "scenario", "seed", "weight")


def _numeric_extras(frame, extras):
    # Extras are text in the front format; columns whose every present value is a number become
    # float64 (also when every value is an integer, so a column's dtype does not change with the
    # values), the others stay text.
    for name in extras:
        values = frame[name]
        present = values.dropna()
        converted = _pandas().to_numeric(present, errors="coerce")
        if len(present) and not converted.isna().any():
            frame[name] = _pandas().to_numeric(values).astype("float64")
    return frame


def _frame(front: dict):
    columns = front["columns"]
    frame = _pandas().DataFrame(columns)
    frame["seed"] = frame["seed"].astype("uint64")
    frame["weight"] = frame["weight"].astype("float64")
    frame["feasible"] = frame["feasible"].astype(bool)
    for name in front["objective_names"]:
        frame[name] = frame[name].astype("float64")
    extras = [c for c in columns if c not in _FIXED and c != "feasible"
              and c not in front["objective_names"]]
    frame = _numeric_extras(frame, extras)
    frame.attrs["directions"] = dict(zip(front["objective_names"], front["directions"]))
    return frame


def read_front(path):
    """A front-format file (docs/front_format.md) as a DataFrame: one row per point, columns in
    file order (solver, scenario, seed, weight, objectives, feasible, extras; numeric extras as
    numbers). df.attrs["directions"] maps each objective to "max" or "min"."""
    return _frame(_core._read_front(os.fspath(path)))


def front_frame(points):
    """ssmc.FrontPoint rows (e.g. from played_front_point) as read_front would return them."""
    return _frame(_core._front_columns(list(points)))


def solve(method: str, scenario=None, seed: int = 1, **options):
    """Runs offline solver `method` (ssmc.solver_names()) on the SSMCMOP of (scenario, seed) as
    `ssmc solve` does, one offline cell of the method registry; options are those of the offline
    cell kind (ssmc.solver_options(): mode, points, budget_evaluations, population, ...). Returns
    the played front rows, equal to the front.csv `ssmc solve` writes (timings aside)."""
    return _frame(_core._solve(method, scenario, int(seed), options))


def _flatten(prefix: str, value, out: dict) -> None:
    if isinstance(value, dict):
        for key, inner in value.items():
            _flatten(f"{prefix}.{key}" if prefix else key, inner, out)
    else:
        out[prefix] = value


TABLES = ("results", "experiments", "cells", "runs", "metrics", "evaluations", "curves", "fronts",
          "trajectories")


def open_results(db):
    """An open result store (ssmc.ResultStore) for many read_results calls: the store's checks
    (an ssmc result store of this schema version, not damaged: ResultStoreError, a ValueError,
    with the CLI's message) run once, here, instead of at every call with a path."""
    return db if isinstance(db, _core.ResultStore) else _core.ResultStore(os.fspath(db))


def _results_frame(raw):
    pd = _pandas()
    frame = pd.DataFrame({k: v for k, v in raw.items() if k not in ("options", "parameters")})
    frame["seed"] = frame["seed"].astype("uint64")
    fixed = set(frame.columns)
    extra_columns: dict = {}
    for source in ("parameters", "options"):
        for row, text in enumerate(raw[source]):
            flat: dict = {}
            _flatten("", json.loads(text), flat)
            for key, value in flat.items():
                name = key if key not in fixed else f"{source}.{key}"
                extra_columns.setdefault(name, [None] * len(frame))[row] = value
    if extra_columns:
        extras = pd.DataFrame(extra_columns, index=frame.index)
        head = frame.drop(columns=["metric", "value"])
        frame = pd.concat([head, extras, frame[["metric", "value"]]], axis=1)
    return frame


def _table_frame(columns: dict):
    # Each column with the dtype of its store column (int64, uint64, float64, bool, object), so an
    # empty selection or one whose floats are all integers keeps the same dtypes.
    pd = _pandas()
    return pd.DataFrame({name: pd.Series(values, dtype=dtype)
                         for name, (dtype, values) in columns.items()})


def read_results(db, table: str = "results", **filters):
    """One table of a result store (docs/experiments.md) as a tidy DataFrame (docs/python.md lists
    every table's columns and dtypes).

    `db` is a path or an open store (open_results). `table` is "results" (the default: one row per
    run and metric with columns experiment, run_key, solver, kind, name, seed, status, wall_s, the
    scenario grid point's parameters and the run's options, one column each, nested tables as
    dotted names, then metric and value; a run without metrics has one row with metric None) or one
    of the store's tables: experiments, cells, runs, metrics, evaluations, curves, fronts,
    trajectories. Every column has the dtype of the store's column, whatever the values. `filters`
    keep the rows equal to each given value, e.g. read_results(db, "curves", experiment="comparison",
    curve="secrecy_per_slot"): a table's own columns and, for a run's results, the run's experiment,
    solver, kind, seed, status and parameters_hash (ssmc.result_filters(table) lists them). The file
    is opened through the C++ ResultStore, so a foreign, newer or damaged file is refused with its
    message."""
    if table not in TABLES:
        raise ValueError(f"unknown table {table!r} of the result store (tables: {', '.join(TABLES)})")
    store = open_results(db)
    if table == "results":
        return _results_frame(store._results(filters))
    return _table_frame(store._table(table, filters))


def result_filters(table: str = "results") -> list:
    """The columns read_results(db, table, ...) can filter on."""
    return list(_core._filter_names(table))
