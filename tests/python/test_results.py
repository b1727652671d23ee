"""ssmc.read_results: the tidy runs x metrics of a result store that `ssmc sweep` wrote, and the
store's own refusals."""
import sqlite3
import subprocess
import unittest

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

    def test_foreign_file_has_the_cli_message(self):
        path = work_dir("foreign") / "not-a-store.db"
        with sqlite3.connect(path) as db:
            db.execute("CREATE TABLE t(x)")
        done = subprocess.run([PROGRAM, "sweep", "--status", "--db", str(path)],
                              capture_output=True, text=True)
        self.assertNotEqual(done.returncode, 0)
        with self.assertRaises(ValueError) as caught:
            ssmc.read_results(path)
        self.assertEqual(str(caught.exception), done.stderr.strip().removeprefix("ssmc: error: "))


if __name__ == "__main__":
    unittest.main()
