"""ssmc.Env and ssmc.VectorEnv: the C++ environments (python/src/env.cpp, vector_env.cpp) with
their spaces. Observations and actions are float64, as the C++ environment computes them."""
import numpy as np

from . import _core
from .spaces import Box


def _reward_space(weights, batch=None):
    # R1 = mu1 W_c rho1 R_SEC >= 0; R2 = -mu2 (E_U + ...) has no finite bound (the kinetic term of
    # Eq. 11 makes a slot's energy negative when the UAV brakes). docs/environment.md.
    if weights is not None:
        return Box(-np.inf, np.inf, () if batch is None else (batch,))
    shape = (2,) if batch is None else (batch, 2)
    return Box(np.broadcast_to([0.0, -np.inf], shape), np.inf, shape)


class Env(_core.Env):
    """The SSMC environment with Gymnasium's conventions (docs/python.md).

    Env(scenario=None, reward_weights=None, full_info=False): scenario None (the embedded
    defaults), a path, a TOML text or an ssmc.Scenario; reward_weights (w1, w2) makes the reward
    the scalar w1 r1 + w2 r2 instead of the 2-vector (r1, r2); full_info puts every field of the
    slot record in step's info, not only the main ones (docs/python.md).
    """

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, scenario=None, reward_weights=None, full_info=False):
        super().__init__(scenario, reward_weights, full_info)
        self.observation_space = Box(-np.inf, np.inf, (self.observation_size,))
        self.action_space = Box(-1.0, 1.0, (self.action_size,))
        self.reward_space = _reward_space(reward_weights)

    def close(self):
        pass


class VectorEnv(_core.VectorEnv):
    """n environments stepped in C++ with the GIL released (docs/python.md).

    VectorEnv(n, scenario=None, reward_weights=None); reset(seed=s) plays seeds s .. s+n-1, and
    each sub-environment's next episode (reset at once when one ends) the seed n further on.
    """

    def __init__(self, n, scenario=None, reward_weights=None):
        super().__init__(n, scenario, reward_weights)
        self.single_observation_space = Box(-np.inf, np.inf, (self.observation_size,))
        self.single_action_space = Box(-1.0, 1.0, (self.action_size,))
        self.observation_space = Box(-np.inf, np.inf, (n, self.observation_size))
        self.action_space = Box(-1.0, 1.0, (n, self.action_size))
        self.reward_space = _reward_space(reward_weights, n)

    def close(self):
        pass
