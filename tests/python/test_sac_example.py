"""examples/python/sac_pytorch.py on a tiny budget: it trains on ssmc.Env, writes a front that
`ssmc pareto compare` reads beside a front of the C++ greedy policy."""
import importlib.util
import os
import subprocess
import sys
import unittest

import ssmc
from helpers import SOURCE_DIR, run_ssmc, work_dir

EXAMPLE = SOURCE_DIR / "examples" / "python" / "sac_pytorch.py"


@unittest.skipUnless(importlib.util.find_spec("torch"), "PyTorch is not installed "
                                                        "(Debian: python3-torch)")
class SacExample(unittest.TestCase):
    def test_short_run_goes_into_pareto_compare(self):
        out = work_dir("sac-example")
        done = subprocess.run(
            [sys.executable, str(EXAMPLE), "--steps", "240", "--start-steps", "80", "--hidden",
             "32", "--batch", "32", "--evaluation-episodes", "2", "--weights", "0.3,0.7",
             "--out", str(out / "sac")], capture_output=True, text=True, env=os.environ.copy())
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("wrote", done.stdout)
        front = ssmc.read_front(out / "sac" / "front.csv")
        self.assertEqual(list(front.solver), ["python-sac", "python-sac"])
        self.assertEqual(list(front.weight), [0.3, 0.7])
        self.assertTrue((front.episodes == 2).all())
        self.assertTrue((front.slots == 80).all())
        # The C++ greedy policy on the same evaluation seeds, as a second method's front.
        seeds = [ssmc.derive_seed(20250101, "evaluation", k) for k in range(2)]
        greedy = ssmc.played_front_point([ssmc.play_episode(None, "greedy", s) for s in seeds],
                                         None, "greedy", 1)
        ssmc.write_front(str(out / "greedy.csv"), [greedy])
        table = run_ssmc("pareto", "compare", str(out / "sac" / "front.csv"),
                         str(out / "greedy.csv"), "--out", str(out / "compare")).stdout
        self.assertIn("python-sac", table)
        self.assertIn("greedy", table)
        self.assertTrue((out / "compare" / "table.csv").exists())


if __name__ == "__main__":
    unittest.main()
