#!/usr/bin/python3
"""The two scripts that turn a result database into the repository's results: scripts/paper-claims.py
(the numbers behind docs/reproduction.md) and scripts/export-results.sh (results/<set>/), run on the
database that the ssmc program writes with the quick sweeps (the notebooks' quick_database test).

Cases (one CTest test each, tests/scripts/CMakeLists.txt):
  paper_claims    every mode of paper-claims.py: its means and Student-t intervals equal `ssmc report`'s
                  summary.csv, its run counts the database's, the optimum's share of itself is 100 %,
                  the slot shares and plateaus equal the stored curves; an unknown experiment is one
                  message and a non-zero exit
  export_results  export-results.sh: the snapshot, report/ per experiment, PROVENANCE.md with the
                  commands verbatim and the database's cell counts; over the size limit the xz copy
                  without decision vectors, from which make-figures.sh redraws a figure; a missing
                  database is one message and exit 2
"""
import argparse
import csv
import json
import lzma
import os
import pathlib
import re
import shutil
import sqlite3
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
from checks import check, failures, run, with_module  # noqa: E402


def table_rows(text: str, first_header: str) -> list:
    """The body rows (lists of cells) of every Markdown table whose first header cell is first_header."""
    rows, inside = [], False
    for line in text.splitlines():
        if not line.startswith("|"):
            inside = False
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if cells[0] == first_header:
            inside = True
        elif inside and not set(cells[0]) <= set("-:"):
            rows.append(cells)
    return rows


def interval_of(text: str):
    """(mean, lo, hi) of 'mean [lo, hi]'; lo and hi None where the text has no interval."""
    m = re.fullmatch(r"(-?[\d.]+)(?: \[(-?[\d.]+), (-?[\d.]+)\])?", text)
    if not m:
        return None
    return tuple(None if g is None else float(g) for g in m.groups())


def report_summary(args, experiment: str) -> dict:
    """`ssmc report`'s summary.csv of one experiment: (grid_point, solver, metric) -> (runs, mean, ci95)."""
    out = args.work / f"report-{experiment}"
    if out.exists():
        shutil.rmtree(out)
    r = run([args.ssmc, "report", "--db", args.db, "--out", out, "--experiment", experiment])
    check(r.returncode == 0, f"ssmc report --experiment {experiment} exits 0")
    path = next(out.glob("*/summary.csv"), None)
    check(path is not None, f"ssmc report wrote {experiment}'s summary.csv")
    if path is None:
        return {}
    return {(row["grid_point"], row["solver"], row["metric"]):
            (int(row["runs"]), float(row["mean"]), float(row["ci95"] or "nan"))
            for row in csv.DictReader(path.open())}


def same_interval(printed, runs: int, mean: float, ci95: float, digits: int) -> bool:
    """A printed 'mean [lo, hi]' (rounded to digits) against the report's mean and half-width."""
    tol = 0.51 * 10 ** -digits
    if printed is None or abs(printed[0] - mean) > tol:
        return False
    if runs < 2:
        return printed[1] is None
    return abs(printed[1] - (mean - ci95)) <= tol and abs(printed[2] - (mean + ci95)) <= tol


def claims(args, *extra) -> subprocess.CompletedProcess:
    r = run(["/usr/bin/python3", args.source / "scripts/paper-claims.py", args.db, *extra],
            env=with_module(args.ssmc))
    if r.returncode != 0:
        print(r.stderr[-3000:])
    return r


def done_runs(db, experiment: str) -> dict:
    with sqlite3.connect(f"file:{db}?mode=ro", uri=True) as c:
        return dict(c.execute("SELECT solver, COUNT(*) FROM runs WHERE experiment = ? AND status = 'done' "
                              "GROUP BY solver", (experiment,)).fetchall())


def claims_comparison(args) -> None:
    r = claims(args, "--experiment", "comparison")
    check(r.returncode == 0, "paper-claims.py on the comparison exits 0")
    check("## Reading: printed" in r.stdout and "alice_cancels" not in r.stdout,
          "one reading, the printed one (the quick comparison does not sweep jamming.alice_cancels)")
    rows = {row[0]: row for row in table_rows(r.stdout, "solver")}
    counts = done_runs(args.db, "comparison")
    check(set(rows) == set(counts), f"one row per solver with finished runs ({sorted(counts)})")
    check(all(int(rows[s][1]) == n for s, n in counts.items() if s in rows), "run counts equal the database's")
    summary = report_summary(args, "comparison")
    for solver, row in rows.items():
        # The quick comparison has no grid: its one grid point is "default".
        runs, mean, ci95 = summary.get(("default", solver, "f1_secrecy_bps_hz"),
                                       (0, float("nan"), float("nan")))
        check(same_interval(interval_of(row[2]), runs, mean, ci95, 3),
              f"{solver}: f1 {row[2]} equals the report's {mean:.3f} +- {ci95:.3f}")
    check(rows.get("optimal", [""] * 4)[3] == "100.0%", "the optimum reaches 100.0 % of itself")
    check(all(rows[s][5] == "—" for s in ("optimal", "non_uav") if s in rows),
          "the references have no share of slots above the non-UAV approach")
    # One UAV solver's share of slots above the non-UAV approach, from the stored per-slot curves.
    with sqlite3.connect(f"file:{args.db}?mode=ro", uri=True) as c:
        above, total = c.execute(
            "SELECT SUM(a.y > b.y), COUNT(*) FROM curves a JOIN runs ra ON ra.run_key = a.run_key "
            "JOIN runs rb ON rb.experiment = ra.experiment AND rb.seed = ra.seed AND rb.solver = 'non_uav' "
            "JOIN curves b ON b.run_key = rb.run_key AND b.idx = a.idx AND b.curve = a.curve "
            "WHERE a.curve = 'secrecy_per_slot' AND ra.experiment = 'comparison' AND ra.solver = 'greedy'"
        ).fetchone()
    check(total > 0 and rows.get("greedy", [""] * 6)[5] == f"{above / total:.1%} of {total}",
          f"greedy beats the non-UAV approach in {above} of {total} slots, as printed "
          f"({rows.get('greedy', [''] * 6)[5]})")
    best = re.search(r"- highest mean f1: \*\*(\S+)\*\* \(([\d.]+)\)", r.stdout)
    feasible_means = {s: interval_of(row[2])[0] for s, row in rows.items() if s not in ("optimal", "non_uav")}
    check(best is not None and float(best.group(2)) >= max(
          v for s, v in feasible_means.items() if s != "random") - 1e-9,
          f"the highest mean f1 named ({best.group(1) if best else None}) is the highest of the feasible solvers")


def claims_sweep(args) -> None:
    key = "uav_model.power_max_dbm"
    r = claims(args, "--experiment", "pmax_sweep", "--sweep", key)
    check(r.returncode == 0, "paper-claims.py --sweep on the P_max sweep exits 0")
    with sqlite3.connect(f"file:{args.db}?mode=ro", uri=True) as c:
        values = sorted({json.loads(p)[key] for (p,) in
                         c.execute("SELECT parameters FROM cells WHERE experiment = 'pmax_sweep'")})
    head = next((l for l in r.stdout.splitlines() if l.startswith("| solver | runs |")), "")
    check(head.split("|")[3:3 + len(values)] == [f" {v:g} " for v in values],
          f"one column per swept value {values} ({head})")
    rows = {row[0]: row for row in table_rows(r.stdout, "solver")}
    counts = done_runs(args.db, "pmax_sweep")
    check(set(rows) == set(counts) and all(int(rows[s][1]) == counts[s] for s in rows),
          f"one row per solver, run counts equal the database's ({counts})")
    summary = report_summary(args, "pmax_sweep")
    for solver, row in rows.items():
        for i, v in enumerate(values):
            runs, mean, ci95 = summary.get((f"{key}={v:g}", solver, "f1_secrecy_bps_hz"),
                                           (0, float("nan"), float("nan")))
            check(same_interval(interval_of(row[2 + i]), runs, mean, ci95, 2),
                  f"{solver} at {v:g} dBm: {row[2 + i]} equals the report's {mean:.2f} +- {ci95:.2f}")
        means = [interval_of(row[2 + i])[0] for i in range(len(values))]
        best = row[2 + len(values)]
        check(best == "flat" if max(means) - min(means) < 0.005 else
              abs(means[values.index(float(best))] - max(means)) <= 0.0051,
              f"{solver}: best at {best} holds the highest mean of {means}")


def claims_hyperparameters(args) -> None:
    r = claims(args, "--experiment", "hyperparameters", "--hyperparameters")
    check(r.returncode == 0, "paper-claims.py --hyperparameters exits 0")
    rows = table_rows(r.stdout, "setting")
    counts = done_runs(args.db, "hyperparameters")
    printed = {(row[0], float(row[1])): row for row in rows}
    expected = {}
    for solver, n in counts.items():
        m = re.fullmatch(r"[\w-]+\[(\w+)=([^\]]+)\]", solver)
        expected[(m.group(1), float(m.group(2)))] = (solver, n)
    check(set(printed) == set(expected), f"one row per varied setting and value ({sorted(expected)})")
    with sqlite3.connect(f"file:{args.db}?mode=ro", uri=True) as c:
        for k, (solver, n) in expected.items():
            row = printed.get(k)
            check(row is not None and row[2].startswith(f"{n} ("), f"{solver}: {n} runs")
            # The plateau of a run: the mean of its last five evaluation returns; then over seeds.
            plateaus = [c.execute(
                "SELECT AVG(y) FROM (SELECT c.y FROM curves c WHERE c.run_key = ? AND c.curve = "
                "'evaluation_return' ORDER BY c.idx DESC LIMIT 5)", (key,)).fetchone()[0]
                for (key,) in c.execute("SELECT run_key FROM runs WHERE experiment = 'hyperparameters' "
                                        "AND solver = ? AND status = 'done'", (solver,))]
            mean = sum(plateaus) / len(plateaus)
            got = interval_of(row[3]) if row else None
            check(got is not None and abs(got[0] - mean) <= 0.051,
                  f"{solver}: plateau {row[3] if row else None} equals the stored curves' {mean:.1f}")
    settings = {k[0] for k in expected}
    for setting in settings:
        check(re.search(rf"^- {setting}: highest plateau at ", r.stdout, re.M) is not None,
              f"a verdict line for {setting}")


def paper_claims(args) -> None:
    claims_comparison(args)
    claims_sweep(args)
    claims_hyperparameters(args)
    r = claims(args, "--experiment", "no_such_study")
    check(r.returncode != 0 and "no finished run of no_such_study" in r.stderr and "Traceback" not in r.stderr,
          f"an unknown experiment: one message, exit {r.returncode}")


def provenance_counts(text: str) -> dict:
    return {row[0]: (int(row[1]), int(row[2])) for row in table_rows(text, "experiment")
            if len(row) == 5}


def database_counts(db) -> dict:
    with sqlite3.connect(f"file:{db}?mode=ro", uri=True) as c:
        return {e: (n, d) for e, n, d in c.execute(
            "SELECT e.experiment, e.run_count, (SELECT COUNT(*) FROM runs r WHERE r.experiment = "
            "e.experiment AND r.status = 'done') FROM experiments e")}


def export(args, out: pathlib.Path, commands, **env) -> subprocess.CompletedProcess:
    if out.exists():
        shutil.rmtree(out)
    r = run(["bash", args.source / "scripts/export-results.sh", args.db, out, *commands],
            env={**os.environ, "SSMC": str(args.ssmc), **env})
    print(r.stdout[-2000:])
    if r.returncode != 0:
        print(r.stderr[-3000:])
    return r


def export_results(args) -> None:
    commands = ["ssmc sweep experiments/studies/comparison.toml --quick --db quick.db   # a comment",
                "ssmc sweep experiments/studies/pmax_sweep.toml --quick --db quick.db --only seed=1"]
    counts = database_counts(args.db)
    out = args.work / "export"
    r = export(args, out, commands)
    check(r.returncode == 0, "export-results.sh exits 0")
    copy = out / "paper.db"
    check(copy.is_file() and not (out / "paper.db.xz").exists(), "a small database is kept as paper.db")
    if copy.is_file():
        check(database_counts(copy) == counts, "the snapshot holds the database's cells and runs")
    for experiment in counts:
        folder = out / "report" / experiment.replace(":", "_")
        check((folder / "summary.csv").is_file(), f"report/{folder.name}/summary.csv written")
        check(not (folder / "fronts").exists() and not (folder / "curves.csv").exists(),
              f"report/{folder.name} leaves the per-run folders and curves to the database copy")
    provenance = (out / "PROVENANCE.md").read_text() if (out / "PROVENANCE.md").is_file() else ""
    check(all(f"\n{c}\n" in provenance for c in commands), "PROVENANCE.md holds the commands verbatim")
    check(provenance_counts(provenance) == counts, "PROVENANCE.md's cells registered and done equal the database's")
    check(not list(out.glob(".paper.db.*")), "no temporary snapshot is left behind")

    # Over the size limit (0 MB): the copy without the fronts' decision vectors, xz-compressed.
    out = args.work / "export-xz"
    r = export(args, out, commands, SSMC_EXPORT_MAX_MB="0")
    xz = out / "paper.db.xz"
    check(r.returncode == 0 and xz.is_file() and not (out / "paper.db").exists(),
          "over the limit: paper.db.xz, no paper.db")
    if xz.is_file():
        unpacked = args.work / "export-xz.db"
        unpacked.write_bytes(lzma.decompress(xz.read_bytes()))
        check(database_counts(unpacked) == counts, "the xz copy holds the database's cells and runs")
        with sqlite3.connect(f"file:{unpacked}?mode=ro", uri=True) as c:
            kept = c.execute("SELECT COUNT(*) FROM fronts WHERE json_extract(extras, '$.decision') "
                             "IS NOT NULL").fetchone()[0]
            rows = c.execute("SELECT COUNT(*) FROM fronts").fetchone()[0]
        with sqlite3.connect(f"file:{args.db}?mode=ro", uri=True) as c:
            original, with_decision = c.execute(
                "SELECT COUNT(*), COUNT(json_extract(extras, '$.decision')) FROM fronts").fetchone()
        check(with_decision > 0, f"{with_decision} front rows of the database carry a decision vector")
        check(kept == 0 and rows == original, f"all {original} front rows kept, none with its decision vector")
        figures = args.work / "export-xz-figures"
        if figures.exists():
            shutil.rmtree(figures)
        r = run(["bash", args.source / "scripts/make-figures.sh", xz, figures,
                 args.source / "notebooks/pmax_sweep.ipynb"], env=with_module(args.ssmc))
        check(r.returncode == 0 and (figures / "figures/pmax_sweep.png").is_file(),
              "make-figures.sh redraws the P_max figure from the xz export alone")
    check("xz-compressed" in (out / "PROVENANCE.md").read_text(), "PROVENANCE.md says the copy is compressed")

    r = run(["bash", args.source / "scripts/export-results.sh", args.work / "no-such.db", args.work / "x"])
    check(r.returncode == 2 and "no such result database" in r.stderr and not (args.work / "x").exists(),
          f"a missing database: one message, exit {r.returncode}, nothing written")


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("--ssmc", type=pathlib.Path, required=True)
    p.add_argument("--source", type=pathlib.Path, required=True)
    p.add_argument("--db", type=pathlib.Path, required=True, help="the quick sweeps' database")
    p.add_argument("--work", type=pathlib.Path, required=True)
    p.add_argument("case", choices=["paper_claims", "export_results"])
    args = p.parse_args()
    args.work = args.work.resolve()
    args.work.mkdir(parents=True, exist_ok=True)
    check(args.db.is_file(), f"{args.db} exists (the notebooks.quick_database test writes it)")
    if args.db.is_file():
        globals()[args.case](args)
    print(f"{args.case}: {len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
