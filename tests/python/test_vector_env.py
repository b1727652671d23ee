"""ssmc.VectorEnv: batched arrays, the same numbers as n separate ssmc.Env, autoreset seeds."""
import math
import unittest

import numpy as np

import ssmc


class VectorEnvTest(unittest.TestCase):
    def test_same_numbers_as_separate_envs(self):
        n, seed = 3, 10
        vec = ssmc.VectorEnv(n)
        obs, infos = vec.reset(seed=seed)
        self.assertEqual(obs.shape, (n, 34))
        np.testing.assert_array_equal(infos["seed"], [10, 11, 12])
        envs = [ssmc.Env() for _ in range(n)]
        singles = np.stack([e.reset(seed=seed + i)[0] for i, e in enumerate(envs)])
        np.testing.assert_array_equal(obs, singles)
        rng = np.random.default_rng(0)
        for t in range(1, 46):  # past the end of the first episodes (40 slots)
            actions = rng.uniform(-1, 1, size=(n, 4))
            obs, rewards, terminated, truncated, infos = vec.step(actions)
            self.assertEqual(rewards.shape, (n, 2))
            self.assertEqual(truncated.dtype, np.bool_)
            self.assertEqual(infos["uav_position"].shape, (n, 1, 3))
            for i, env in enumerate(envs):
                o, r, _, tr, info = env.step(actions[i])
                self.assertEqual(tr, truncated[i])
                np.testing.assert_array_equal(r, rewards[i])
                self.assertEqual(info["secrecy_rate_bps_hz"], infos["secrecy_rate_bps_hz"][i])
                np.testing.assert_array_equal(info["interference_eve_dbm"],
                                              infos["interference_eve_dbm"][i])
                self.assertEqual(infos["_final_observation"][i], tr)
                if tr:
                    np.testing.assert_array_equal(infos["final_observation"][i], o)
                    o, _ = env.reset(seed=seed + i + n)  # the autoreset's seed
                np.testing.assert_array_equal(obs[i], o)
            self.assertEqual(bool(truncated.all()), t == 40)
        np.testing.assert_array_equal(infos["seed"], [13, 14, 15])

    def test_weighted_rewards(self):
        vec = ssmc.VectorEnv(2, reward_weights=(1.0, 0.5))
        vec.reset(seed=1)
        _, rewards, *_ = vec.step(np.zeros((2, 4)))
        self.assertEqual(rewards.shape, (2,))
        self.assertEqual(vec.reward_space.shape, (2,))

    def test_errors(self):
        vec = ssmc.VectorEnv(2)
        with self.assertRaisesRegex(ValueError, r"call reset\(seed\) first"):
            vec.step(np.zeros((2, 4)))
        vec.reset(seed=1)
        with self.assertRaisesRegex(ValueError, r"actions must have shape \(2, 4\); got shape "
                                                r"\(4,\)"):
            vec.step(np.zeros(4))
        bad = np.zeros((2, 4))
        bad[1, 3] = math.nan
        with self.assertRaisesRegex(ValueError, r"actions\[1\]\[3\] is not finite"):
            vec.step(bad)
        with self.assertRaisesRegex(ValueError, "n = 0"):
            ssmc.VectorEnv(0)


if __name__ == "__main__":
    unittest.main()
