"""marinabench: benchmark learned sensor selection for maritime surveillance.

Importing the package registers the Gymnasium environment ``marinabench/Marina-v0`` (Gymnasium's
convention: ``import marinabench; gymnasium.make("marinabench/Marina-v0", routes=...)``). Only
gymnasium's registry is imported here; the environment module loads on the first ``make``. numba's
cache is pointed at a folder keyed by the kernels' sources (:mod:`marinabench.core.numba_cache`).
"""

import gymnasium as _gym

from marinabench.core import numba_cache as _numba_cache

_numba_cache.configure()  # before any kernel loads: a cache keyed by the kernels' sources (see the module)

ENV_ID = "marinabench/Marina-v0"
"""The Gymnasium id of :class:`marinabench.envs.marina.MarinaEnv`."""

if ENV_ID not in _gym.registry:
    _gym.register(id=ENV_ID, entry_point="marinabench.envs.marina:MarinaEnv")
