"""ssmc.gym: registration of ssmc/Ssmc-v0 with real gymnasium.spaces. Skipped, with the reason,
where Gymnasium is not installed (Debian 12 has no package of it)."""
import importlib.util
import unittest

import numpy as np

HAVE_GYMNASIUM = importlib.util.find_spec("gymnasium") is not None


@unittest.skipUnless(HAVE_GYMNASIUM, "gymnasium is not installed (no Debian 12 package); "
                                     "ssmc.gym needs it")
class GymRegistration(unittest.TestCase):
    def test_make_gives_the_same_numbers_as_ssmc_env(self):
        import gymnasium
        import ssmc
        import ssmc.gym  # noqa: F401  (registers ssmc/Ssmc-v0)
        env = gymnasium.make("ssmc/Ssmc-v0")
        self.assertIsInstance(env.observation_space, gymnasium.spaces.Box)
        self.assertIsInstance(env.action_space, gymnasium.spaces.Box)
        self.assertEqual(env.action_space.shape, (4,))
        obs, _ = env.reset(seed=3)
        ref = ssmc.Env()
        ref_obs, _ = ref.reset(seed=3)
        np.testing.assert_array_equal(obs, ref_obs)
        action = np.full(4, 0.25)
        _, reward, _, _, info = env.step(action)
        _, ref_reward, _, _, ref_info = ref.step(action)
        np.testing.assert_array_equal(reward, ref_reward)
        self.assertEqual(info["secrecy_rate_bps_hz"], ref_info["secrecy_rate_bps_hz"])


class WithoutGymnasium(unittest.TestCase):
    @unittest.skipIf(HAVE_GYMNASIUM, "gymnasium is installed")
    def test_import_fails_clearly_and_the_rest_works(self):
        import ssmc
        with self.assertRaises(ImportError):
            import ssmc.gym  # noqa: F401
        self.assertEqual(ssmc.Env().action_space.shape, (4,))


if __name__ == "__main__":
    unittest.main()
