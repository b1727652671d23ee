"""Gymnasium registration: `import ssmc.gym` registers "ssmc/Ssmc-v0", so that
gymnasium.make("ssmc/Ssmc-v0", scenario=..., reward_weights=...) gives a gymnasium.Env with real
gymnasium.spaces over ssmc.Env. Importing this module without Gymnasium raises ImportError."""
import gymnasium
import numpy as np
from gymnasium import spaces

from .env import Env

ENV_ID = "ssmc/Ssmc-v0"


class SsmcGymEnv(gymnasium.Env):
    """ssmc.Env as a gymnasium.Env: the same numbers, with gymnasium.spaces.Box spaces (float64)
    and reward_space for multi-objective (MO-Gymnasium style) use."""

    metadata = {"render_modes": []}

    def __init__(self, scenario=None, reward_weights=None, full_info=False, render_mode=None):
        if render_mode is not None:
            raise ValueError(f"render_mode={render_mode!r}: ssmc renders nothing")
        self.env = Env(scenario, reward_weights, full_info)
        n_obs, n_act = self.env.observation_size, self.env.action_size
        self.observation_space = spaces.Box(-np.inf, np.inf, (n_obs,), np.float64)
        self.action_space = spaces.Box(-1.0, 1.0, (n_act,), np.float64)
        r = self.env.reward_space
        self.reward_space = spaces.Box(r.low, r.high, r.shape, np.float64)
        self.render_mode = None

    def reset(self, *, seed=None, options=None):
        # gymnasium.Env.reset seeds self.np_random; the episode itself comes from `seed` through
        # ssmc's seeding scheme (docs/python.md).
        super().reset(seed=seed)
        if seed is None and self.env.episode_seed is None:
            seed = int(self.np_random.integers(0, 2**63))
        return self.env.reset(seed=seed, options=options)

    def step(self, action):
        return self.env.step(action)


if ENV_ID not in gymnasium.envs.registry:
    gymnasium.register(id=ENV_ID, entry_point=SsmcGymEnv,
                       max_episode_steps=None, disable_env_checker=False)
