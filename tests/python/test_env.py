"""ssmc.Env: Gymnasium's reset/step shapes and dtypes, the same numbers as the C++ environment
(against the trajectory.csv of `ssmc simulate` and the C++ episode loop), and its errors."""
import csv
import math
import subprocess
import unittest

import numpy as np

import ssmc
from helpers import PROGRAM, run_ssmc, work_dir

SEED = 7


def read_trajectory(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def play_python(policy_name: str, seed: int):
    """An episode stepped from Python: the scripted policy acts on ssmc.Env."""
    env = ssmc.Env(full_info=True)
    policy = ssmc.ScriptedPolicy(policy_name)
    env.reset(seed=seed)
    policy.begin_episode(env)
    infos, rewards = [], []
    while True:
        obs, reward, terminated, truncated, info = env.step(policy.act(env))
        infos.append(info)
        rewards.append(reward)
        if terminated or truncated:
            return infos, rewards


class EnvShapes(unittest.TestCase):
    def test_reset_and_step_shapes_and_dtypes(self):
        env = ssmc.Env()
        obs, info = env.reset(seed=1)
        self.assertEqual(obs.shape, (34,))
        self.assertEqual(obs.dtype, np.float64)
        self.assertEqual(info, {"seed": 1, "slot": 0})
        self.assertEqual(env.observation_space.shape, (34,))
        self.assertEqual(env.action_space.shape, (4,))
        self.assertEqual(env.action_space.dtype, np.float64)
        np.testing.assert_array_equal(env.action_space.low, -np.ones(4))
        np.testing.assert_array_equal(env.reward_space.low, [0.0, -np.inf])
        self.assertTrue(env.observation_space.contains(obs))
        obs, reward, terminated, truncated, info = env.step(np.zeros(4))
        self.assertEqual(obs.shape, (34,))
        self.assertEqual(reward.shape, (2,))
        self.assertEqual(reward.dtype, np.float64)
        self.assertIs(terminated, False)
        self.assertIs(truncated, False)
        self.assertEqual(info["slot"], 1)
        self.assertEqual(info["uav_position"].shape, (1, 3))
        self.assertEqual(info["interference_alice_dbm"].shape, (1,))
        self.assertEqual(info["interference_eve_dbm"].shape, (1,))
        for key in ("secrecy_rate_bps_hz", "energy_j", "c5_violated", "c6_violated",
                    "c7_violated", "out_of_region", "alice_position", "eve_position"):
            self.assertIn(key, info)
        self.assertNotIn("distance_uav_eve_m", info)
        np.testing.assert_array_equal(info["reward"], reward)
        full = ssmc.Env(full_info=True)
        full.reset(seed=1)
        full_info = full.step(np.zeros(4))[4]
        self.assertEqual(full_info["distance_uav_eve_m"].shape, (1, 1))
        self.assertEqual(set(full_info), set(ssmc.play_episode(None, "hover", 1).slots[0]))
        for key, value in info.items():
            np.testing.assert_array_equal(full_info[key], value, err_msg=key)

    def test_episode_is_truncated_after_its_slots(self):
        env = ssmc.Env()
        env.reset(seed=3)
        for t in range(1, env.max_episode_steps + 1):
            _, _, terminated, truncated, _ = env.step(env.action_space.sample())
            self.assertFalse(terminated)
            self.assertEqual(truncated, t == env.max_episode_steps)
        with self.assertRaisesRegex(ValueError, r"^SsmcEnv::step: the episode ended after 40 "
                                                r"slots; call reset\(seed\)$"):
            env.step(np.zeros(4))

    def test_reset_without_a_seed_plays_the_next_seed(self):
        env = ssmc.Env()
        env.reset(seed=41)
        _, info = env.reset()
        self.assertEqual(info["seed"], 42)
        first, _ = env.reset()
        again, _ = ssmc.Env().reset(seed=43)
        np.testing.assert_array_equal(first, again)

    def test_weighted_reward_is_the_weighted_sum(self):
        vector_env, scalar_env = ssmc.Env(), ssmc.Env(reward_weights=(0.3, 0.7))
        vector_env.reset(seed=5)
        scalar_env.reset(seed=5)
        action = np.array([0.2, -0.4, 0.1, 0.5])
        _, r, *_ = vector_env.step(action)
        _, s, *_ = scalar_env.step(action)
        self.assertIsInstance(s, float)
        self.assertEqual(s, 0.3 * r[0] + 0.7 * r[1])
        self.assertEqual(scalar_env.reward_space.shape, ())


class SameNumbersAsCpp(unittest.TestCase):
    """Same seed, same numbers: Python steps against `ssmc simulate` and the C++ episode loop."""

    def check_against_simulate(self, policy: str):
        out = work_dir(f"simulate-{policy}")
        run_ssmc("simulate", "--policy", policy, "--seed", str(SEED), "--out", str(out))
        rows = read_trajectory(out / "trajectory.csv")
        infos, rewards = play_python(policy, SEED)
        self.assertEqual(len(rows), len(infos))
        # trajectory.csv holds 10 significant digits ({:.10g}); Python's format gives the same text.
        g = lambda v: f"{float(v):.10g}"
        for row, info, reward in zip(rows, infos, rewards):
            expected = {
                "uav0_x_m": info["uav_position"][0, 0], "uav0_y_m": info["uav_position"][0, 1],
                "uav0_z_m": info["uav_position"][0, 2], "uav0_power_dbm": info["uav_power_dbm"][0],
                "uav0_energy_j": info["uav_energy_j"][0], "uav0_c5_margin_j": info["c5_margin_j"][0],
                "alice0_x_m": info["alice_position"][0, 0], "eve0_y_m": info["eve_position"][0, 1],
                "rate_alice0_bps_hz": info["rate_alice_bps_hz"][0],
                "rate_eve0_bps_hz": info["rate_eve_bps_hz"][0],
                "secrecy_rate_bps_hz": info["secrecy_rate_bps_hz"], "energy_j": info["energy_j"],
                "interference_alice0_dbm": info["interference_alice_dbm"][0],
                "interference_eve0_dbm": info["interference_eve_dbm"][0],
                "satellite_elevation_deg": info["satellite_elevation_deg"],
                "reward_secrecy": reward[0], "reward_energy": reward[1],
            }
            for column, value in expected.items():
                self.assertEqual(row[column], g(value), f"slot {row['slot']}, {column}")
            for column, key in (("c6_violated", "c6_violated"), ("c7_violated", "c7_violated"),
                                ("out_of_region", "out_of_region")):
                self.assertEqual(row[column], "1" if info[key] else "0")
        # The same episode through the C++ loop writes the same files, byte for byte.
        again = work_dir(f"episode-{policy}")
        ssmc.play_episode(None, policy, SEED).write(str(again))
        self.assertEqual((again / "trajectory.csv").read_bytes(),
                         (out / "trajectory.csv").read_bytes())

    def test_greedy_matches_simulate(self):
        self.check_against_simulate("greedy")

    def test_random_matches_simulate(self):
        self.check_against_simulate("random")

    def test_bit_for_bit_with_the_cpp_episode_loop(self):
        infos, rewards = play_python("greedy", SEED)
        episode = ssmc.play_episode(None, "greedy", SEED)
        self.assertEqual(len(episode.slots), len(infos))
        for cpp, py in zip(episode.slots, infos):
            for key, value in cpp.items():
                np.testing.assert_array_equal(py[key], value, err_msg=key)
        f1 = sum(i["secrecy_rate_bps_hz"] / len(infos) for i in infos)
        self.assertEqual(f1, episode.f1_secrecy_bps_hz)

    def test_python_policy_through_the_cpp_loop(self):
        env = ssmc.Env()
        obs, _ = env.reset(seed=11)
        actions = []
        act = lambda o: np.tanh(o[:4])
        while True:
            actions.append(act(obs))
            obs, _, _, truncated, info = env.step(actions[-1])
            if truncated:
                break
        episode = ssmc.play_episode(None, act, 11, name="tanh")
        self.assertEqual(episode.policy, "tanh")
        self.assertEqual(episode.slots[-1]["secrecy_rate_bps_hz"], info["secrecy_rate_bps_hz"])


class Errors(unittest.TestCase):
    def setUp(self):
        self.env = ssmc.Env()
        self.env.reset(seed=1)

    def test_step_before_reset(self):
        with self.assertRaisesRegex(ValueError, r"^SsmcEnv::step: call reset\(seed\) first$"):
            ssmc.Env().step(np.zeros(4))

    def test_wrong_shape(self):
        with self.assertRaisesRegex(ValueError, r"^Env.step: action: expected a 1-dimensional "
                                                r"array, got shape \(2, 2\)$"):
            self.env.step(np.zeros((2, 2)))
        with self.assertRaisesRegex(ValueError, r"^SsmcEnv::step: action has 3 entries, expected "
                                                r"4 per UAV = 4$"):
            self.env.step([0.0, 0.0, 0.0])

    def test_nan_and_inf(self):
        for bad in (math.nan, math.inf):
            with self.assertRaisesRegex(ValueError, r"^SsmcEnv::step: action\[2\] is not finite; "
                                                    r"actions must lie in \[-1, 1\]$"):
                self.env.step([0.0, 0.0, bad, 0.0])
        self.assertEqual(self.env.slot, 0)  # nothing was played

    def test_unknown_reset_option(self):
        with self.assertRaisesRegex(ValueError, "unknown option 'speed'"):
            self.env.reset(seed=1, options={"speed": 2})

    def test_bad_reward_weights(self):
        with self.assertRaisesRegex(ValueError, "reward_weights: nan is not finite"):
            ssmc.Env(reward_weights=(math.nan, 1.0))

    def test_bad_scenario_has_the_cli_message(self):
        folder = work_dir("bad-scenario")
        path = folder / "bad.toml"
        path.write_text("[time]\nslot_count = -4\n")
        done = subprocess.run([PROGRAM, "scenario", "check", str(path)], capture_output=True,
                              text=True)
        self.assertEqual(done.returncode, 2)
        cli_message = done.stderr.strip().removeprefix("ssmc: error: ")
        with self.assertRaises(ssmc.ScenarioError) as caught:
            ssmc.Env(str(path))
        self.assertEqual(str(caught.exception), cli_message)
        self.assertIsInstance(caught.exception, ValueError)
        with self.assertRaisesRegex(ssmc.ScenarioError, "slot_count"):
            ssmc.Env("[time]\nslot_count = -4\n")  # the same as a TOML text
        with self.assertRaisesRegex(ssmc.ScenarioError, "cannot open the scenario file"):
            ssmc.Env(str(folder / "missing.toml"))
        with self.assertRaisesRegex(ValueError, "expected None, an ssmc.Scenario, a path or a TOML"):
            ssmc.Env(42)

    def test_scenario_path_that_is_no_readable_file(self):
        # A directory was read as an empty text (the default scenario's hash) and /dev/zero for
        # 1 GiB; each is refused as the command line refuses it, naming the path and why.
        folder = work_dir("scenario-reader")
        for path, why in [(".", "is a directory"), (str(folder), "is a directory"),
                          ("/dev/zero", "not a regular file"),
                          ("/proc/self/mem", "cannot read the scenario file")]:
            with self.subTest(path=path):
                with self.assertRaisesRegex(ssmc.ScenarioError, why) as caught:
                    ssmc.Scenario(path)
                self.assertIn(path + ": cannot read the scenario file", str(caught.exception))
                done = subprocess.run([PROGRAM, "scenario", "check", path], capture_output=True,
                                      text=True)
                self.assertEqual(done.returncode, 2)
                if why == "is a directory":  # the command line's own check of FILE says it first
                    self.assertIn("is a directory", done.stderr)
                else:
                    self.assertEqual(done.stderr.strip().removeprefix("ssmc: error: "),
                                     str(caught.exception))
        with self.assertRaisesRegex(ssmc.ScenarioError, "is a directory"):
            ssmc.Scenario(folder)  # a path object too

    def test_scenario_round_trip(self):
        scenario = ssmc.Scenario()
        again = ssmc.Scenario(scenario.to_toml())
        self.assertEqual(scenario.hash, again.hash)
        self.assertEqual(ssmc.Env(again).observation_size, 34)


if __name__ == "__main__":
    unittest.main()
