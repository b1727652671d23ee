"""ssmc.pareto and fronts: the hypervolume equals `ssmc pareto hv` on the same file, indicators on
known sets, read_front, and ssmc.solve's rows equal those `ssmc solve` writes."""
import subprocess
import unittest

import numpy as np

import ssmc
from helpers import PROGRAM, SOURCE_DIR, run_ssmc, work_dir

EXAMPLE = SOURCE_DIR / "tests" / "data" / "pareto" / "example_front.csv"


class Hypervolume(unittest.TestCase):
    def test_front_file_equals_the_cli(self):
        front = ssmc.read_front(EXAMPLE)
        self.assertEqual(front.attrs["directions"], {"f1_secrecy_bps_hz": "max",
                                                     "f2_energy_j": "min"})
        points, maximise = ssmc.pareto.front_points(front)
        self.assertEqual(points.shape, (3, 2))  # the infeasible row is left out
        for reference in ([0.0, 200.0], [1.0, 181.5]):
            cli = run_ssmc("pareto", "hv", "--ref", ",".join(map(str, reference)), str(EXAMPLE))
            hv = ssmc.pareto.hypervolume(points, reference, maximise=maximise)
            self.assertEqual(repr(hv), cli.stdout.strip())

    def test_plain_rows_equal_the_cli(self):
        rng = np.random.default_rng(17)
        points = rng.uniform(0, 1, size=(200, 3))
        path = work_dir("hv-plain") / "points.txt"
        np.savetxt(path, points, fmt="%.17g")
        cli = run_ssmc("pareto", "hv", "--ref", "1.5,1.5,1.5", str(path))
        self.assertEqual(repr(ssmc.pareto.hypervolume(points, [1.5, 1.5, 1.5])), cli.stdout.strip())

    def test_known_values(self):
        points = np.array([[1.0, 2.0], [2.0, 1.0], [2.5, 2.5]])
        self.assertEqual(ssmc.pareto.hypervolume(points, [3.0, 3.0]), 3.0)
        np.testing.assert_array_equal(ssmc.pareto.exclusive_contributions(points, [3.0, 3.0]),
                                      [1.0, 1.0, 0.0])
        np.testing.assert_array_equal(ssmc.pareto.non_dominated_indices(points), [0, 1])
        self.assertEqual([list(f) for f in ssmc.pareto.non_dominated_sort(points)], [[0, 1], [2]])
        front = points[:2]
        self.assertEqual(ssmc.pareto.inverted_generational_distance_plus(front, front), 0.0)
        self.assertEqual(ssmc.pareto.additive_epsilon(front, front), 0.0)
        self.assertEqual(ssmc.pareto.coverage(front, points), 1.0)
        # maximise negates: the same set in natural units gives the same value
        natural = points * [-1.0, 1.0]
        self.assertEqual(ssmc.pareto.hypervolume(natural, [-3.0, 3.0], maximise=[True, False]), 3.0)

    def test_errors_have_the_cli_messages(self):
        with self.assertRaisesRegex(ValueError, "reference"):
            ssmc.pareto.hypervolume([[1.0, 5.0]], [3.0, 3.0])
        bad = work_dir("bad-front") / "front.csv"
        bad.write_text("# directions: max,min\nsolver,scenario,seed,weight,f1,f2,feasible\n"
                       "a,b,1,,abc,2,true\n")
        done = subprocess.run([PROGRAM, "pareto", "hv", "--ref", "0,10", str(bad)],
                              capture_output=True, text=True)
        self.assertNotEqual(done.returncode, 0)
        with self.assertRaises(ValueError) as caught:
            ssmc.read_front(bad)
        self.assertEqual(str(caught.exception), done.stderr.strip().removeprefix("ssmc: error: "))

    def test_non_finite_points_are_refused(self):
        # NaN compares false with every number: the finite point was dropped (or kept, with the
        # rows swapped), generational_distance gave inf and spacing nan, without an error.
        nan, inf = float("nan"), float("inf")
        p = ssmc.pareto
        for rows in ([[nan, 1.0], [1.0, 2.0]], [[1.0, 2.0], [nan, 1.0]]):
            with self.assertRaisesRegex(ValueError, r"non_dominated_indices: point \d, objective 0 "
                                                    r"is nan; every objective must be finite"):
                p.non_dominated_indices(rows)
        finite = [[0.0, 1.0], [1.0, 0.0]]
        cases = [
            (lambda: p.generational_distance([[inf, 0.0]], finite),
             "generational_distance: approximation: point 0, objective 0 is inf"),
            (lambda: p.spacing([[1.0, 2.0], [nan, 1.0], [0.0, 3.0]]),
             "spacing: point 1, objective 0 is nan"),
            (lambda: p.non_dominated_sort([[1.0, -inf]]), "point 0, objective 1 is -inf"),
            (lambda: p.crowding_distance([[1.0, 2.0], [2.0, nan]]), "objective 1 is nan"),
            (lambda: p.hypervolume([[1.0, nan]], [3.0, 3.0]), "hypervolume: point 0, objective 1"),
            (lambda: p.exclusive_contributions([[nan, 1.0]], [3.0, 3.0]), "objective 0 is nan"),
            (lambda: p.inverted_generational_distance(finite, [[0.0, nan]]),
             "inverted_generational_distance: reference: point 0, objective 1 is nan"),
            (lambda: p.inverted_generational_distance_plus(finite, [[0.0, nan]]), "is nan"),
            (lambda: p.additive_epsilon([[nan, 0.0]], finite), "additive_epsilon: approximation"),
            (lambda: p.coverage(finite, [[nan, 0.0]]), "coverage: B: point 0"),
            # named as written, not negated: inf stays inf under maximise
            (lambda: p.hypervolume([[inf, 1.0]], [0.0, 3.0], maximise=[True, False]),
             "point 0, objective 0 is inf;"),
            # the C++ functions refuse it as well, under the binding's name
            (lambda: ssmc._core.pareto.non_dominated_indices(np.array([[nan, 1.0], [1.0, 2.0]])),
             "non_dominated_indices: point 0, objective 0 is nan"),
            # a finite reference far from the points: the hypervolume overflows (it was inf)
            (lambda: p.hypervolume([[1.0, 2.0], [2.0, 1.0]], [3.0, 1.797e308]),
             "the hypervolume overflows a double"),
        ]
        for call, message in cases:
            with self.subTest(message=message):
                with self.assertRaisesRegex(ValueError, message):
                    call()
        # finite input keeps its results
        self.assertEqual(p.hypervolume([[1.0, 2.0], [2.0, 1.0]], [3.0, 1e300]), 2e300)
        np.testing.assert_array_equal(p.non_dominated_indices([[1.0, 2.0], [2.0, 1.0]]), [0, 1])



class Fronts(unittest.TestCase):
    def test_solve_rows_equal_ssmc_solve(self):
        out = work_dir("solve")
        run_ssmc("solve", "--solver", "mopso", "--seed", "2", "--budget", "2000", "--population",
                 "20", "--out", str(out))
        written = ssmc.read_front(out / "front.csv")
        solved = ssmc.solve("mopso", None, 2, budget_evaluations=2000, population=20)
        self.assertGreater(len(solved), 1)
        timings = ["seconds"]
        self.assertEqual(list(solved.columns), list(written.columns))
        self.assertTrue(solved.drop(columns=timings).equals(written.drop(columns=timings)))

    def test_solve_errors(self):
        with self.assertRaisesRegex(ValueError, "psychic"):
            ssmc.solve("psychic")
        with self.assertRaisesRegex(ValueError, "points"):
            ssmc.solve("nlopt-slsqp", None, 1, points=-3)
        with self.assertRaisesRegex(ValueError, "colour"):
            ssmc.solve("mopso", None, 1, colour="red")

    def test_played_rows_round_trip(self):
        episodes = [ssmc.play_episode(None, "greedy", s) for s in (1, 2)]
        row = ssmc.played_front_point(episodes, None, "greedy", 1)
        self.assertAlmostEqual(row.objectives[0], np.mean([e.f1_secrecy_bps_hz for e in episodes]))
        path = work_dir("played") / "front.csv"
        ssmc.write_front(str(path), [row])
        back = ssmc.read_front(path)
        self.assertTrue(back.equals(ssmc.front_frame([row])))
        self.assertEqual(back["episodes"].iloc[0], 2)
        # Numeric extras are float64 even where every value is an integer (or 0).
        for name in ("episodes", "slots", "hard_violation_slots", "violation_share"):
            self.assertEqual(back[name].dtype, np.float64, name)


if __name__ == "__main__":
    unittest.main()
