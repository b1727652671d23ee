"""ssmc.read_results: the tidy runs x metrics and every table of a result store that `ssmc sweep`
wrote, with declared dtypes and equality filters, and the store's own refusals."""
import math
import sqlite3
import subprocess
import unittest

import numpy as np

import ssmc
from helpers import PROGRAM, run_ssmc, work_dir

STUDY = """name = "pytest_tiny"
description = "two scripted policies on two seeds"
seeds = [1, 2]

[[solver]]
kind = "policy"
name = "hover"

[[solver]]
kind = "policy"
name = "greedy"
label = "greedy-loose"
[solver.options]
violation_probability = 0.2
"""


class ReadResults(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        folder = work_dir("results")
        (folder / "tiny.toml").write_text(STUDY)
        cls.db = folder / "results.db"
        run_ssmc("sweep", str(folder / "tiny.toml"), "--db", str(cls.db), "--jobs", "1")

    def test_one_row_per_run_and_metric(self):
        frame = ssmc.read_results(self.db)
        with sqlite3.connect(self.db) as db:
            runs = db.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
            metrics = db.execute("SELECT COUNT(*) FROM metrics").fetchone()[0]
            f1 = dict(db.execute(
                "SELECT r.solver || ':' || r.seed, m.value FROM runs r JOIN metrics m "
                "USING (run_key) WHERE m.name = 'f1_secrecy_bps_hz'").fetchall())
        self.assertEqual(runs, 4)
        self.assertEqual(len(frame), metrics)
        self.assertEqual(set(frame.solver), {"hover", "greedy-loose"})
        self.assertEqual(list(frame.columns[:8]), ["experiment", "run_key", "solver", "kind",
                                                   "name", "seed", "status", "wall_s"])
        self.assertEqual(list(frame.columns[-2:]), ["metric", "value"])
        loose = frame[frame.solver == "greedy-loose"]
        self.assertTrue((loose.violation_probability == 0.2).all())
        self.assertTrue(frame[frame.solver == "hover"].violation_probability.isna().all())
        rows = frame[frame.metric == "f1_secrecy_bps_hz"]
        self.assertEqual(len(rows), 4)
        for _, row in rows.iterrows():
            self.assertEqual(row.value, f1[f"{row.solver}:{row.seed}"])

    def test_every_table_as_the_file_holds_it(self):
        store = ssmc.open_results(self.db)
        with sqlite3.connect(self.db) as db:
            for table in ssmc.frames.TABLES[1:]:
                frame = ssmc.read_results(store, table)
                count = db.execute(f"SELECT COUNT(*) FROM {table}").fetchone()[0]
                self.assertEqual(len(frame), count, table)
            runs = ssmc.read_results(store, "runs")
            stored = [r[0] for r in db.execute("SELECT run_key FROM runs ORDER BY rowid")]
            curve = db.execute("SELECT run_key, curve, idx, y FROM curves ORDER BY run_key, curve, "
                               "idx LIMIT 1").fetchone()
        self.assertEqual(list(runs.run_key), stored, "runs in the order they were stored")
        curves = ssmc.read_results(store, "curves")
        self.assertEqual(tuple(curves.iloc[0][["run_key", "curve", "idx", "y"]]), curve)

    def test_dtypes_are_declared_not_inferred(self):
        store = ssmc.open_results(self.db)
        expected = {
            "experiments": {"run_count": "int64", "description": "object"},
            "runs": {"seed": "uint64", "wall_s": "float64", "error": "object"},
            "metrics": {"value": "float64"},
            "evaluations": {"idx": "int64", "episode": "int64", "f1_secrecy_bps_hz": "float64"},
            "curves": {"idx": "int64", "x": "float64", "y": "float64"},
            "fronts": {"feasible": "bool", "weight": "float64", "violation_share": "float64",
                       "slots": "float64", "episodes": "float64", "mode": "object"},
            "trajectories": {"csv": "object"},
        }
        for table, columns in expected.items():
            every = ssmc.read_results(store, table)
            nothing = {"experiment": "no such"} if table == "experiments" else {"run_key": "none"}
            empty = ssmc.read_results(store, table, **nothing)
            self.assertTrue(empty.empty, table)
            self.assertEqual(list(every.columns), list(empty.columns), table)
            for column, dtype in columns.items():
                self.assertEqual(str(every[column].dtype), dtype, f"{table}.{column}")
                self.assertEqual(str(empty[column].dtype), dtype, f"{table}.{column} (no row)")
        # Every curve x of these runs is a slot number (an integer), yet stays float64.
        x = ssmc.read_results(store, "curves").x
        self.assertTrue((x == x.round()).all() and x.dtype == np.float64)

    def test_front_extras_are_columns(self):
        fronts = ssmc.read_results(self.db, "fronts")
        self.assertGreater(len(fronts), 0)
        self.assertNotIn("extras", fronts.columns)
        self.assertEqual(list(fronts.columns[:6]), ["run_key", "idx", "f1_secrecy_bps_hz",
                                                    "f2_energy_j", "feasible", "weight"])
        with sqlite3.connect(self.db) as db:
            slots = db.execute("SELECT json_extract(extras, '$.slots') FROM fronts ORDER BY "
                               "run_key, idx").fetchall()
        self.assertEqual(list(fronts.slots), [float(s[0]) for s in slots])
        # Policies write no offline extras: the columns are there, empty.
        self.assertTrue(fronts["mode"].isna().all() and fronts.iterations.isna().all())

    def test_filters(self):
        store = ssmc.open_results(self.db)
        hover = ssmc.read_results(store, "runs", solver="hover", seed=2)
        self.assertEqual(len(hover), 1)
        key = hover.run_key.iloc[0]
        curves = ssmc.read_results(store, "curves", run_key=key)
        self.assertEqual(set(curves.run_key), {key})
        by_run = ssmc.read_results(store, "metrics", solver="hover", seed=np.int64(2))
        self.assertEqual(set(by_run.run_key), {key})
        self.assertEqual(len(ssmc.read_results(store, "metrics", experiment="pytest_tiny",
                                               status="done")),
                         len(ssmc.read_results(store, "metrics")))
        results = ssmc.read_results(store, solver="greedy-loose")
        self.assertEqual(set(results.solver), {"greedy-loose"})
        self.assertIn("curve", ssmc.result_filters("curves"))
        self.assertIn("experiment", ssmc.result_filters("curves"))

    def test_bad_table_or_filter_is_one_error(self):
        for call, words in (
                (lambda: ssmc.read_results(self.db, "nope"), "unknown table 'nope'"),
                (lambda: ssmc.read_results(self.db, "curves", colour="red"),
                 "no filter 'colour' on the curves table"),
                (lambda: ssmc.read_results(self.db, "runs", seed="1"),
                 "filter 'seed' on the runs table: expected an integer"),
                (lambda: ssmc.read_results(self.db, "runs", solver=1.5), "expected an int or a str")):
            with self.assertRaises(ValueError) as caught:
                call()
            self.assertIn(words, str(caught.exception))

    def test_the_reports_interval(self):
        mean, half = ssmc.pareto.mean_interval([1.0, None, 2.0, float("nan"), 4.0])
        self.assertAlmostEqual(mean, 7.0 / 3.0, places=15)
        std = np.std([1.0, 2.0, 4.0], ddof=1)
        t_975_2 = 4.302652729749464  # Student's t 97.5 % quantile, 2 degrees of freedom
        self.assertAlmostEqual(half, t_975_2 * std / math.sqrt(3.0), places=12)
        self.assertEqual(half, ssmc.pareto.confidence_half_width_95(std, 3))
        one = ssmc.pareto.mean_interval([5.0])
        self.assertEqual(one[0], 5.0)
        self.assertTrue(math.isnan(one[1]))
        self.assertTrue(all(math.isnan(v) for v in ssmc.pareto.mean_interval([])))

    def test_foreign_file_has_the_cli_message(self):
        path = work_dir("foreign") / "not-a-store.db"
        with sqlite3.connect(path) as db:
            db.execute("CREATE TABLE t(x)")
        done = subprocess.run([PROGRAM, "sweep", "--status", "--db", str(path)],
                              capture_output=True, text=True)
        self.assertNotEqual(done.returncode, 0)
        with self.assertRaises(ssmc.ResultStoreError) as caught:
            ssmc.read_results(path)
        self.assertIsInstance(caught.exception, ValueError)
        self.assertEqual(str(caught.exception), done.stderr.strip().removeprefix("ssmc: error: "))


if __name__ == "__main__":
    unittest.main()
