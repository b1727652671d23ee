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
    # numbers (float64), the others stay text.
    for name in extras:
        values = frame[name]
        present = values.dropna()
        converted = _pandas().to_numeric(present, errors="coerce")
        if len(present) and not converted.isna().any():
            frame[name] = _pandas().to_numeric(values)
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


def read_results(db):
    """The runs of a result store (docs/experiments.md), tidy: one row per run and metric with
    columns experiment, run_key, solver, kind, name, seed, status, wall_s, the scenario grid
    point's parameters and the run's options (one column each; nested tables as dotted names),
    metric and value. A failed run has one row with metric None. The file is opened through the
    C++ ResultStore, so a foreign, newer or damaged file is refused with its message."""
    pd = _pandas()
    raw = _core._read_results(os.fspath(db))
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
