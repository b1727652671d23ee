#!/usr/bin/env python3
"""The comparison study's numbers behind the paper's claims, per reading of the jamming at Alice.

Reads a result database (`ssmc sweep experiments/studies/comparison.toml --variant paper`) and prints,
for each reading (jamming.alice_cancels false = as printed, true = Alice cancels the known jamming):

* per solver: runs, mean f1 (bit/s/Hz) and f2 (J/slot) of the played episodes with the 95 % Student-t
  interval over seeds, and mean f1 as a share of the theoretical optimum on the same realisations;
* per UAV-assisted solver: the share of (seed, slot) pairs in which its secrecy rate beats the non-UAV
  approach's on the same realisation (the paper: "at every slot");
* which solver has the highest mean f1 and the lowest mean f2 among those whose runs are mostly
  feasible, and whether its interval is apart from the runner-up's.

With --sweep KEY (the P_max and I_0 sweeps, fig:compareP and fig:compareI0) it prints instead, per
reading and solver, the mean f1 with its interval at each swept value, the swept value where the mean
f1 is highest, the Spearman correlation of f1 with the swept value over all runs, and the largest
drop of the mean between neighbouring values (where a knee would be).

With --hyperparameters (the hyper-parameters study, fig:compare2) it prints, per reading and per
varied setting (learning rate, neurons, update rate), the plateau of the evaluation return (the mean
of the last five evaluations of each run, then over seeds with its interval) and the played episodes'
mean f1, and which value is highest on each, with whether its interval is apart from the runner-up's.

Usage: scripts/paper-claims.py DB [--experiment comparison:paper]
       scripts/paper-claims.py DB --experiment pmax_sweep:paper --sweep uav_model.power_max_dbm
       scripts/paper-claims.py DB --experiment i0_sweep:paper --sweep radio.interference_limit_dbm
       scripts/paper-claims.py DB --experiment hyperparameters:paper --hyperparameters
Runs on Debian's /usr/bin/python3 (pandas, scipy) with the ssmc Python module (target ssmc_python)
of the build folder SSMC_PYTHON names (its python/ folder), by default build/release/python, as
scripts/make-figures.sh: it reads the database through ssmc.read_results and takes its intervals
from ssmc.pareto, the report's.
"""
import argparse
import json
import os
import pathlib
import sys

import pandas as pd
from scipy import stats

_MODULE = pathlib.Path(os.environ.get("SSMC_PYTHON") or
                       pathlib.Path(__file__).resolve().parents[1] / "build/release/python")
if not list(_MODULE.glob("ssmc/_core*.so")):
    sys.exit(f"paper-claims: no ssmc Python module in {_MODULE} (ssmc/_core*.so); build it with: "
             "cmake --build --preset release --target ssmc_python (or set SSMC_PYTHON to another "
             "build's python folder)")
sys.path.insert(0, str(_MODULE))
import ssmc  # noqa: E402

REFERENCES = ("optimal", "non_uav")


def interval(values):
    """(mean, lo, hi) of the report's 95 % Student-t interval; lo and hi NaN below two values."""
    mean, half = ssmc.pareto.mean_interval(pd.Series(values, dtype="float64").to_numpy())
    return mean, mean - half, mean + half


def interval_text(c, digits):
    """`mean [lo, hi]` of an interval(), the mean alone where one run gives no interval."""
    if pd.isna(c[0]):
        return "—"
    return f"{c[0]:.{digits}f}" + ("" if pd.isna(c[1]) else f" [{c[1]:.{digits}f}, {c[2]:.{digits}f}]")


def curve(db, name, experiment):
    """One stored curve of every run of the experiment (the curves table holds every study's)."""
    return ssmc.read_results(db, "curves", curve=name, experiment=experiment)[["run_key", "idx", "y"]]


def reading_of(parameters):
    return "alice_cancels" if json.loads(parameters).get("jamming.alice_cancels") else "printed"


def sweep_claims(runs, key):
    """fig:compareP / fig:compareI0: f1 against the swept value, per reading and solver."""
    runs = runs.assign(value=runs.parameters.map(lambda p: json.loads(p).get(key)))
    values = sorted(runs.value.dropna().unique())
    for reading, group in runs.groupby("reading"):
        print(f"## Reading: {reading} ({key})\n")
        head = " | ".join(f"{v:g}" for v in values)
        print(f"| solver | runs | {head} | best at | Spearman rho (p) | largest drop |")
        print("|---|---:|" + "---:|" * len(values) + "---:|---:|---|")
        for solver, g in group.groupby("solver"):
            cells, means = [], []
            for v in values:
                f1 = interval(g[g.value == v].f1_secrecy_bps_hz)
                means.append(f1[0])
                cells.append(interval_text(f1, 2))
            m = pd.Series(means, index=values).dropna()
            d = g.dropna(subset=["f1_secrecy_bps_hz"])
            rho = stats.spearmanr(d.value, d.f1_secrecy_bps_hz) if d.value.nunique() > 1 else None
            rho_text = "—" if rho is None or pd.isna(rho[0]) else f"{rho[0]:+.2f} ({rho[1]:.2g})"
            drops = m.diff().iloc[1:]
            if drops.empty:
                drop_text = "—"
            elif drops.min() >= -0.005:
                drop_text = "none"
            else:
                to = drops.idxmin()
                drop_text = f"{drops.min():+.2f} from {m.index[m.index.get_loc(to) - 1]:g} to {to:g}"
            best = "—" if m.empty else ("flat" if m.max() - m.min() < 0.005 else f"{m.idxmax():g}")
            print(f"| {solver} | {len(g)} | " + " | ".join(cells) + f" | {best} | {rho_text} | {drop_text} |")
        print()


PLATEAU_EVALUATIONS = 5


def best_of(column):
    """The value with the highest mean and whether its interval is apart from the runner-up's."""
    ranked = sorted(((v, c) for v, c in column.items() if not pd.isna(c[0])), key=lambda vc: -vc[1][0])
    if len(ranked) < 2:
        return "—"
    (v1, c1), (v2, c2) = ranked[0], ranked[1]
    if pd.isna(c1[1]) or pd.isna(c2[2]):
        return f"{v1:g} (then {v2:g}; no interval from one seed)"
    return f"{v1:g} ({'apart from' if c1[1] > c2[2] else 'overlaps'} {v2:g})"


def hyperparameter_claims(runs, evaluations):
    """fig:compare2: per reading and varied setting, the evaluation-return plateau and played f1."""
    plateau = (evaluations.sort_values("idx").groupby("run_key").y
               .apply(lambda y: y.iloc[-PLATEAU_EVALUATIONS:].mean()).rename("plateau"))
    runs = runs.merge(plateau, left_on="run_key", right_index=True, how="left")
    settings = runs.solver.str.extract(r"\[(\w+)=([^\]]+)\]")
    runs = runs.assign(setting=settings[0], value=settings[1].astype(float))
    for reading, group in runs.groupby("reading"):
        print(f"## Reading: {reading} (plateau: mean of the last {PLATEAU_EVALUATIONS} evaluation returns)\n")
        print("| setting | value | runs (seeds) | evaluation-return plateau [95 % CI] | played f1 [95 % CI] |")
        print("|---|---:|---|---:|---:|")
        best = []
        for setting, g in group.groupby("setting"):
            plateaus, f1s = {}, {}
            for value, h in g.groupby("value"):
                plateaus[value] = interval(h.plateau)
                f1s[value] = interval(h.f1_secrecy_bps_hz)
                seeds = ",".join(str(s) for s in sorted(h.seed))
                print(f"| {setting} | {value:g} | {len(h)} ({seeds}) | {interval_text(plateaus[value], 1)} | "
                      f"{interval_text(f1s[value], 2)} |")
            best.append((setting, best_of(plateaus), best_of(f1s)))
        print()
        for setting, by_plateau, by_f1 in best:
            print(f"- {setting}: highest plateau at {by_plateau}; highest played f1 at {by_f1}")
        print()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("database")
    parser.add_argument("--experiment", default="comparison:paper")
    parser.add_argument("--sweep", metavar="KEY", help="the swept grid key of a sweep study")
    parser.add_argument("--hyperparameters", action="store_true",
                        help="the hyper-parameters study's claims (fig:compare2)")
    args = parser.parse_args()
    try:
        db = ssmc.open_results(args.database)
    except ValueError as e:  # missing, foreign, newer or damaged: the store's own message
        sys.exit(f"paper-claims: {e}")
    runs = ssmc.read_results(db, "runs", experiment=args.experiment, status="done")
    cells = ssmc.read_results(db, "cells", experiment=args.experiment)
    runs = runs[["run_key", "solver", "kind", "seed", "parameters_hash"]].astype({"seed": "int64"})
    runs = runs.merge(cells[["parameters_hash", "parameters"]], on="parameters_hash").drop(
        columns="parameters_hash")
    if runs.empty:
        sys.exit(f"{args.database}: no finished run of {args.experiment}")
    runs["reading"] = runs.parameters.map(reading_of)
    metrics = ssmc.read_results(db, "metrics")
    wide = metrics.pivot_table(index="run_key", columns="name", values="value").reset_index()
    runs = runs.merge(wide, on="run_key", how="left")
    if args.sweep:
        sweep_claims(runs, args.sweep)
        return
    if args.hyperparameters:
        hyperparameter_claims(runs, curve(db, "evaluation_return", args.experiment))
        return
    slots = curve(db, "secrecy_per_slot", args.experiment).merge(runs[["run_key", "solver", "seed", "reading"]], on="run_key")

    for reading, group in runs.groupby("reading"):
        print(f"## Reading: {reading}\n")
        optimum = group[group.solver == "optimal"].set_index("seed").f1_secrecy_bps_hz
        print("| solver | runs | f1 mean [95 % CI] | f1 / optimum | f2 mean [95 % CI] | slots above non-UAV |")
        print("|---|---:|---:|---:|---:|---:|")
        base = slots[(slots.reading == reading) & (slots.solver == "non_uav")][["seed", "idx", "y"]]
        rows = []
        for solver, g in group.groupby("solver"):
            f1 = interval(g.f1_secrecy_bps_hz)
            f2 = interval(g.f2_energy_j) if solver not in REFERENCES else (float("nan"),) * 3
            share_opt = (g.set_index("seed").f1_secrecy_bps_hz / optimum).dropna().mean()
            above = "—"
            if solver not in REFERENCES:
                mine = slots[(slots.reading == reading) & (slots.solver == solver)]
                both = mine.merge(base, on=["seed", "idx"], suffixes=("", "_non_uav"))
                if len(both):
                    above = f"{(both.y > both.y_non_uav).mean():.1%} of {len(both)}"
            rows.append((solver, g, f1, f2))
            f2_text = "—" if solver in REFERENCES else f"{f2[0]:.3f} [{f2[1]:.3f}, {f2[2]:.3f}]"
            print(f"| {solver} | {len(g)} | {f1[0]:.3f} [{f1[1]:.3f}, {f1[2]:.3f}] | "
                  f"{share_opt:.1%} | {f2_text} | {above} |")
        print()
        # Ranked: the UAV-assisted solvers whose runs are mostly feasible (random is not).
        uav = [r for r in rows if r[0] not in REFERENCES and r[1].feasible.mean() >= 0.5]
        for label, index, best in (("highest mean f1", 2, max), ("lowest mean f2", 3, min)):
            ranked = sorted(uav, key=lambda r: r[index][0], reverse=best is max)
            if len(ranked) < 2:
                continue
            first, second = ranked[0], ranked[1]
            apart = (first[index][1] > second[index][2]) if best is max else (first[index][2] < second[index][1])
            print(f"- {label}: **{first[0]}** ({first[index][0]:.3f}), then {second[0]} "
                  f"({second[index][0]:.3f}); intervals {'apart' if apart else 'overlap'}")
        print()


if __name__ == "__main__":
    main()
