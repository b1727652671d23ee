#!/usr/bin/python3
"""The study notebooks against databases that the ssmc program writes (never a hand-made schema).

Cases (one CTest test each, tests/notebooks/CMakeLists.txt):
  quick_database              every study's quick sweep into WORK/quick.db (fixture of the next two)
  every_notebook              scripts/make-figures.sh on it: every notebook executes, every expected
                              figure exists as PNG (>= 200 dpi) and PDF, sized for a two-column paper
  hypervolume_matches_report  the hypervolume in the figures equals `ssmc report`'s runs.csv
  missing_study               a database holding one study: the other notebooks print one message
                              naming the study and its sweep command, draw nothing, no traceback
  foreign_file                a text file and a foreign SQLite file: one clear message, no traceback
"""
import argparse
import csv
import pathlib
import shutil
import sqlite3
import struct
import subprocess
import sys
import time
import tomllib

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
from checks import check, failures, python_module, run, with_module  # noqa: E402

STUDIES = ["secrecy_episode", "comparison", "pmax_sweep", "i0_sweep", "appendix_a_two_uavs",
           "appendix_b_trajectories", "appendix_c_constraints", "appendix_d_latency",
           "hyperparameters"]
# Figures of each notebook; those marked "drl" need deep-RL runs (training curves) in the store.
EXPECTED = {
    "hyperparameters": [("hyperparameters_reward", "drl")],
    "secrecy_episode": [("secrecy_vs_optimum", None), ("uav_vs_non_uav", None)],
    "comparison": [("comparison_bars", None), ("convergence", "drl"), ("pareto_fronts", None),
                   ("hypervolume_box", None)],
    "pmax_sweep": [("pmax_sweep", None)],
    "i0_sweep": [("i0_sweep", None)],
    "appendix_a_two_uavs": [("multi_uav_trajectories", None), ("multi_uav_bars", None)],
    "appendix_b_trajectories": [("scenario_3d", None)],
    "appendix_c_constraints": [("constraint_violations", None)],
    "appendix_d_latency": [("decision_latency", None)],
}
MAX_WIDTH_IN = 7.16 + 0.3  # IEEEtran \textwidth; tight bounding boxes may add a few points


def toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    return "[" + ", ".join(toml_value(x) for x in v) + "]"


def toml_text(table: dict, prefix: str = "") -> str:
    """TOML of a parsed study: scalars first, then sub-tables and arrays of tables."""
    lines, nested = [], []
    for k, v in table.items():
        if isinstance(v, dict):
            nested.append((k, v, False))
        elif isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
            nested.append((k, v, True))
        else:
            lines.append(f"{k} = {toml_value(v)}")
    text = "\n".join(lines) + "\n"
    for k, v, array in nested:
        name = f"{prefix}{k}"
        for item in (v if array else [v]):
            text += f"\n[[{name}]]\n" if array else f"\n[{name}]\n"
            text += toml_text(item, name + ".")
    return text


def merge(base: dict, over: dict) -> dict:
    out = dict(base)
    for k, v in over.items():
        out[k] = merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


# A tiny budget over the quick one: the test checks that every figure is drawn from what the
# program writes, not what the learners reach (the main job and the study runs do that).
TINY_BUDGET = {"episodes": 6, "evaluation_every": 3, "evaluation_episodes": 1,
               "validation_episodes": 2, "agent": {"warmup_steps": 80},
               "budget_evaluations": 200, "population": 20}


def fast_study(args, study: str) -> pathlib.Path:
    """The study's quick variant (its seeds, grid, scenario, name, solver list) on a tiny budget,
    keeping of its solvers those whose cells take well under a second there: references, scripted
    policies, the deep-RL learners and MOPSO (in each offline mode the study runs it in), so that
    the clairvoyant front and the hypervolume shares are drawn. The gradient solvers are left out: one Ipopt or
    SLSQP cell takes seconds to minutes even with the quick budget."""
    spec = tomllib.loads((args.source / "experiments/studies" / f"{study}.toml").read_text())
    quick = spec.pop("quick", {})
    spec.pop("paper", None)  # its solver list names solvers this test leaves out
    # The quick budget over the full one, as `ssmc sweep --quick` applies them (the deep-RL cells
    # would otherwise train for the full budget's episodes).
    spec["budget"] = merge(merge(spec.pop("budget", {}), quick.get("budget", {})), TINY_BUDGET)
    spec["seeds"] = quick.get("seeds", spec["seeds"])
    if "grid" in quick:
        spec["grid"] = merge(spec.get("grid", {}), quick["grid"])
    # The quick variant's solver list, as `ssmc sweep --quick` keeps it, then only the fast kinds.
    if "solvers" in quick:
        spec["solver"] = [s for s in spec["solver"] if s.get("label", s["name"]) in quick["solvers"]]
    spec["solver"] = [s for s in spec["solver"] if s["kind"] in ("reference", "policy", "drl")
                      or (s["kind"] == "offline" and s["name"] == "mopso")]
    if quick.get("solver_grid"):
        for s in spec["solver"]:
            if s.get("label") in quick["solver_grid"]:
                s["grid"] = quick["solver_grid"][s["label"]]
    path = args.work / "studies" / f"{study}.toml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(toml_text(spec))
    return path


def sweep(args, study: str, db: pathlib.Path) -> None:
    started = time.time()
    # Two workers, as the main job on this 2-core machine; the Ipopt cells that could not share a
    # process are not among the solvers kept here.
    r = run([args.ssmc, "sweep", fast_study(args, study), "--db", db, "--silent", "--jobs", "2"])
    print(r.stdout.strip(), f"({time.time() - started:.1f} s)")
    if r.returncode != 0:
        print(r.stderr[-3000:])
    check(r.returncode == 0, f"ssmc sweep {study} (fast quick variant) exits 0")


def make_figures(args, db, out: pathlib.Path, notebooks) -> subprocess.CompletedProcess:
    if out.exists():
        shutil.rmtree(out)
    r = run(["bash", args.source / "scripts/make-figures.sh", db, out] +
            [args.source / "notebooks" / f"{n}.ipynb" for n in notebooks], env=with_module(args.ssmc))
    print(r.stdout[-4000:])
    if r.returncode != 0:
        print(r.stderr[-4000:])
    return r


def png_size(path: pathlib.Path) -> tuple:
    """Width, height (px) and dpi (from the pHYs chunk) of a PNG."""
    data = path.read_bytes()
    width, height = struct.unpack(">II", data[16:24])
    dpi = None
    at = data.find(b"pHYs")
    if at > 0:
        ppm_x, _, unit = struct.unpack(">IIB", data[at + 4:at + 13])
        if unit == 1:
            dpi = ppm_x * 0.0254
    return width, height, dpi


def drl_runs(db: pathlib.Path, study: str) -> int:
    with sqlite3.connect(db) as c:
        return c.execute("SELECT COUNT(*) FROM runs WHERE experiment IN (?, ?) AND kind = 'drl' "
                         "AND status = 'done'", (study, f"{study}:quick")).fetchone()[0]


def quick_database(args) -> None:
    args.work.mkdir(parents=True, exist_ok=True)
    db = args.work / "quick.db"
    for suffix in ("", "-wal", "-shm"):
        pathlib.Path(f"{db}{suffix}").unlink(missing_ok=True)
    for study in STUDIES:
        sweep(args, study, db)
    check(db.is_file(), f"{db} written")


def every_notebook(args) -> None:
    db = args.work / "quick.db"
    check(db.is_file(), f"{db} exists (the quick_database test writes it)")
    if not db.is_file():
        return
    out = args.work / "figures-all"
    r = make_figures(args, db, out, list(EXPECTED))
    check(r.returncode == 0, "scripts/make-figures.sh exits 0 on the quick database")
    timings = {row["notebook"]: row for row in
               csv.DictReader((out / "timings.tsv").open(), delimiter="\t")}
    for notebook, figures in EXPECTED.items():
        check(timings.get(notebook, {}).get("status") == "ok", f"{notebook}.ipynb executed")
        page = (out / "html" / f"{notebook}.html").read_text(errors="ignore")
        check("Traceback" not in page, f"{notebook}.html holds no traceback")
        for name, needs in figures:
            if needs == "drl" and drl_runs(db, notebook) == 0:
                # This build has no deep-RL cell kind: the sweep left the learners out, so the
                # notebook must say why the figure is absent instead of drawing an empty one.
                said = (f"figure {name} not drawn" in page or
                        f"Study &#39;{notebook}&#39; has no finished runs" in page or
                        f"Study '{notebook}' has no finished runs" in page)
                check(said and not (out / "figures" / f"{name}.png").exists(),
                      f"{name}: no deep-RL runs in this build, the notebook says so")
                continue
            png, pdf = out / "figures" / f"{name}.png", out / "figures" / f"{name}.pdf"
            check(png.is_file() and pdf.is_file(), f"{name}.png and {name}.pdf written")
            if png.is_file():
                w, h, dpi = png_size(png)
                check(dpi is not None and dpi >= 200, f"{name}.png at {dpi} dpi (>= 200)")
                check(dpi is not None and w / dpi <= MAX_WIDTH_IN,
                      f"{name}.png {w / (dpi or 1):.2f} in wide (<= {MAX_WIDTH_IN})")
            if pdf.is_file():
                check(pdf.read_bytes()[:5] == b"%PDF-", f"{name}.pdf is a PDF")
    index = out / "index.html"
    check(index.is_file() and "decision_latency.png" in index.read_text(),
          "index.html links the figures")
    # The sweep figures name the comparison's methods that a sweep did not run (one name per
    # solver, its offline modes folded), so an absent method reads as not run.
    python_module(args.ssmc)
    sys.path.insert(0, str(args.source / "notebooks"))
    import ssmc_plots
    store = ssmc_plots.Store(db)
    swept = {ssmc_plots.base_name(s) for s in store.study("pmax_sweep").solvers()}
    compared = {ssmc_plots.base_name(s) for s in store.study("comparison").solvers()}
    absent = ssmc_plots.not_swept(store.study("pmax_sweep"))
    check(len(absent) == len(set(absent)) and set(absent) == compared - swept and absent,
          f"the P_max figure names the comparison's methods it did not run ({absent})")


def same_per_run(ours_frame, column: str, report_csv: pathlib.Path, what: str) -> dict:
    """Checks that the figures' `column` per (solver, seed) equals the report's CSV; returns the
    report's values."""
    ours = {(r.solver, int(r.seed)): getattr(r, column) for r in ours_frame.itertuples()}
    theirs = {(row["solver"], int(row["seed"])): float(row[column])
              for row in csv.DictReader(report_csv.open())}
    check(len(theirs) > 0 and set(ours) == set(theirs),
          f"the same {len(theirs)} runs carry a {what} (figures: {len(ours)})")
    worst = max((abs(ours[k] - theirs[k]) for k in theirs if k in ours), default=float("inf"))
    check(worst <= 1e-9, f"{what}s equal the report's (largest difference {worst:.2e})")
    return theirs


def hypervolume_matches_report(args) -> None:
    db = args.work / "quick.db"
    report = args.work / "report"
    if report.exists():
        shutil.rmtree(report)
    r = run([args.ssmc, "report", "--db", db, "--out", report, "--experiment", "comparison"])
    check(r.returncode == 0, "ssmc report exits 0")
    runs_csv = next(report.glob("*/hypervolume/runs.csv"), None)
    check(runs_csv is not None, "ssmc report wrote hypervolume/runs.csv")
    if runs_csv is None:
        return
    python_module(args.ssmc)
    sys.path.insert(0, str(args.source / "notebooks"))
    import ssmc_plots
    study = ssmc_plots.Store(db).study("comparison")
    theirs = same_per_run(ssmc_plots.run_hypervolumes(study), "hypervolume", runs_csv,
                          "hypervolume")
    check(any(v > 0 for v in theirs.values()), "some run has a positive hypervolume")
    # The share of the clairvoyant hypervolume, per run, as in the report's summary table.
    share_csv = next(report.glob("*/hv_share.csv"), None)
    check(share_csv is not None, "ssmc report wrote hv_share.csv")
    if share_csv is None:
        return
    theirs = same_per_run(ssmc_plots.run_hv_shares(study), "hv_share", share_csv,
                          "hypervolume share")
    clairvoyant = [v for (solver, _), v in theirs.items() if "mode=clairvoyant" in solver]
    check(clairvoyant and all(abs(v - 1.0) <= 1e-12 for v in clairvoyant),
          "the only clairvoyant solver's share is 1 on every seed")


def missing_study(args) -> None:
    db = args.work / "latency-only.db"
    for suffix in ("", "-wal", "-shm"):
        pathlib.Path(f"{db}{suffix}").unlink(missing_ok=True)
    sweep(args, "appendix_d_latency", db)
    out = args.work / "figures-missing"
    r = make_figures(args, db, out, ["comparison", "pmax_sweep", "appendix_d_latency"])
    check(r.returncode == 0, "make-figures exits 0 when studies are missing")
    for study in ("comparison", "pmax_sweep"):
        page = (out / "html" / f"{study}.html").read_text(errors="ignore")
        check(f"Study &#39;{study}&#39; is not in" in page or f"Study '{study}' is not in" in page,
              f"{study}.html names the missing study")
        check(f"ssmc sweep experiments/studies/{study}.toml --quick --db {db}" in page,
              f"{study}.html gives the sweep command")
        check("Traceback" not in page, f"{study}.html holds no traceback")
    drawn = sorted(p.name for p in (out / "figures").glob("*"))
    check(drawn == ["decision_latency.pdf", "decision_latency.png"],
          f"only the present study is drawn ({drawn})")


def foreign_file(args) -> None:
    args.work.mkdir(parents=True, exist_ok=True)
    text = args.work / "not-a-database.db"
    text.write_text("hello\n")
    foreign = args.work / "foreign.db"
    foreign.unlink(missing_ok=True)
    with sqlite3.connect(foreign) as c:
        c.execute("CREATE TABLE t(x)")
    for path, message in ((text, "not an SQLite database"),
                          (foreign, "not an ssmc result store")):
        out = args.work / f"figures-{path.stem}"
        r = make_figures(args, path, out, ["comparison"])
        page = (out / "html" / "comparison.html").read_text(errors="ignore")
        check(r.returncode == 0 and message in page and "Traceback" not in page,
              f"{path.name}: '{message}', no traceback")
    check(text.read_text() == "hello\n", "the foreign file is left untouched")


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("--ssmc", type=pathlib.Path, required=True)
    p.add_argument("--source", type=pathlib.Path, required=True)
    p.add_argument("--work", type=pathlib.Path, required=True)
    p.add_argument("case", choices=["quick_database", "every_notebook",
                                    "hypervolume_matches_report", "missing_study",
                                    "foreign_file"])
    args = p.parse_args()
    args.work = args.work.resolve()
    started = time.time()
    globals()[args.case](args)
    print(f"{args.case}: {len(failures)} failure(s), {time.time() - started:.1f} s")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
