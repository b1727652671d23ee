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

Usage: scripts/paper-claims.py DB [--experiment comparison:paper]
       scripts/paper-claims.py DB --experiment pmax_sweep:paper --sweep uav_model.power_max_dbm
       scripts/paper-claims.py DB --experiment i0_sweep:paper --sweep radio.interference_limit_dbm
Runs on Debian's /usr/bin/python3 (pandas, scipy).
"""
import argparse
import json
import sqlite3
import sys

import pandas as pd
from scipy import stats

REFERENCES = ("optimal", "non_uav")


def interval(values):
    values = pd.Series(values).dropna()
    n = len(values)
    mean = values.mean()
    if n < 2:
        return mean, float("nan"), float("nan")
    half = stats.t.ppf(0.975, n - 1) * values.std(ddof=1) / n ** 0.5
    return mean, mean - half, mean + half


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
                cells.append("—" if pd.isna(f1[0]) else
                             f"{f1[0]:.2f}" + ("" if pd.isna(f1[1]) else f" [{f1[1]:.2f}, {f1[2]:.2f}]"))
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


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("database")
    parser.add_argument("--experiment", default="comparison:paper")
    parser.add_argument("--sweep", metavar="KEY", help="the swept grid key of a sweep study")
    args = parser.parse_args()
    db = sqlite3.connect(f"file:{args.database}?mode=ro", uri=True)
    runs = pd.read_sql_query(
        "SELECT r.run_key, r.solver, r.kind, r.seed, c.parameters FROM runs r JOIN cells c "
        "ON c.experiment = r.experiment AND c.parameters_hash = r.parameters_hash "
        "WHERE r.experiment = ? AND r.status = 'done'", db, params=(args.experiment,))
    if runs.empty:
        sys.exit(f"{args.database}: no finished run of {args.experiment}")
    runs["reading"] = runs.parameters.map(reading_of)
    metrics = pd.read_sql_query("SELECT run_key, name, value FROM metrics", db)
    wide = metrics.pivot_table(index="run_key", columns="name", values="value").reset_index()
    runs = runs.merge(wide, on="run_key", how="left")
    if args.sweep:
        sweep_claims(runs, args.sweep)
        return
    slots = pd.read_sql_query(
        "SELECT run_key, idx, y FROM curves WHERE curve = 'secrecy_per_slot'", db)
    slots = slots.merge(runs[["run_key", "solver", "seed", "reading"]], on="run_key")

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
