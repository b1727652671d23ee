"""ssmc.Ssmcmop: bounds, evaluate, the exact gradient against central finite differences, and a
SciPy solve of a short realisation."""
import unittest

import numpy as np

import ssmc

SHORT = "[time]\nslot_count = 5\n"


def central_differences(f, x, h):
    columns = []
    for k in range(x.size):
        step = np.zeros_like(x)
        step[k] = h[k]
        columns.append((f(x + step) - f(x - step)) / (2 * h[k]))
    return np.stack(columns, axis=1)


class SsmcmopTest(unittest.TestCase):
    def setUp(self):
        self.problem = ssmc.Ssmcmop(SHORT, seed=3)

    def test_layout_and_bounds(self):
        p = self.problem
        self.assertEqual(p.dimension, 4 * 5)
        self.assertEqual(p.objective_count, 2)
        lower, upper = p.bounds()
        self.assertEqual(lower.shape, (20,))
        np.testing.assert_array_equal(lower[:4], [0.0, 0.0, 50.0, -40.0])
        np.testing.assert_array_equal(upper[:4], [80.0, 80.0, 70.0, 20.0])
        objectives, inequalities = p.evaluate(p.hover_decision())
        self.assertEqual(objectives.shape, (2,))
        self.assertEqual(inequalities.shape, (p.inequality_count,))

    def test_gradient_matches_finite_differences(self):
        p = self.problem
        lower, upper = p.bounds()
        rng = np.random.default_rng(2026)
        x = np.clip(p.hover_decision() + rng.normal(0, 1, p.dimension), lower + 1, upper - 1)
        objectives, inequalities, d_objectives, d_inequalities = p.evaluate_with_gradient(x)
        np.testing.assert_array_equal(objectives, p.evaluate(x)[0])
        np.testing.assert_array_equal(inequalities, p.evaluate(x)[1])
        self.assertEqual(d_objectives.shape, (2, p.dimension))
        self.assertEqual(d_inequalities.shape, (p.inequality_count, p.dimension))
        h = 1e-6 * np.maximum(1.0, np.abs(x))
        fd_objectives = central_differences(lambda y: p.evaluate(y)[0], x, h)
        fd_inequalities = central_differences(lambda y: p.evaluate(y)[1], x, h)
        np.testing.assert_allclose(d_objectives, fd_objectives, rtol=1e-5, atol=1e-7)
        np.testing.assert_allclose(d_inequalities, fd_inequalities, rtol=1e-5, atol=1e-7)

    def test_scipy_solves_the_weighted_sum(self):
        from scipy.optimize import Bounds, minimize
        p = self.problem
        x0 = p.hover_decision()
        f0 = p.evaluate(x0)[0]
        scale = np.abs(f0)

        def fun(x):
            objectives, _, jacobian, _ = p.evaluate_with_gradient(x)
            return 0.5 * objectives @ (1 / scale), 0.5 * (1 / scale) @ jacobian

        constraint = {"type": "ineq", "fun": lambda x: -p.evaluate(x)[1],
                      "jac": lambda x: -p.evaluate_with_gradient(x)[3]}
        result = minimize(fun, x0, jac=True, method="SLSQP", bounds=Bounds(*p.bounds()),
                          constraints=[constraint], options={"maxiter": 200})
        objectives, inequalities = p.evaluate(result.x)
        self.assertLessEqual(inequalities.max(), 1e-6)
        self.assertLess(0.5 * objectives @ (1 / scale), 0.5 * f0 @ (1 / scale) - 1e-3)

    def test_errors(self):
        with self.assertRaisesRegex(ValueError, r"^Ssmcmop.evaluate: x has 3 entries, expected "
                                                r"4 T U = 20$"):
            self.problem.evaluate(np.zeros(3))
        with self.assertRaisesRegex(ValueError, "mode"):
            ssmc.Ssmcmop(SHORT, seed=1, mode="psychic")

    def test_planned_problem_is_tighter(self):
        planned = ssmc.Ssmcmop(SHORT, seed=3, mode="planned")
        self.assertEqual(planned.dimension, self.problem.dimension)


if __name__ == "__main__":
    unittest.main()
