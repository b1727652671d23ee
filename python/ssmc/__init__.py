"""ssmc: secure satellite-maritime communication with UAV friendly jamming (docs/python.md).

The C++ toolkit from Python: the environment (Env, VectorEnv), the SSMCMOP (Ssmcmop), the offline
solvers (solve), the pareto library and its statistics (ssmc.pareto), fronts and the result store
(read_front, write_front, open_results, read_results). `import ssmc.gym` registers ssmc/Ssmc-v0
with Gymnasium when it is installed.
"""
from ._core import (Episode, FrontPoint, ResultStore, ResultStoreError, Scenario, ScenarioError,
                    ScriptedPolicy, Ssmcmop, derive_seed, play_episode, played_front_point,
                    policy_names, solver_names, solver_options, write_front)
from .env import Env, VectorEnv
from .frames import front_frame, open_results, read_front, read_results, result_filters, solve
from .spaces import Box
from . import pareto

__all__ = [
    "Box", "derive_seed", "Env", "Episode", "FrontPoint", "ResultStore", "ResultStoreError", "Scenario",
    "ScenarioError", "ScriptedPolicy", "Ssmcmop", "VectorEnv", "front_frame", "open_results", "pareto",
    "play_episode", "played_front_point", "policy_names", "read_front", "read_results",
    "result_filters", "solve", "solver_names", "solver_options", "write_front",
]
