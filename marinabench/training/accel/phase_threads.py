"""torch's intra-op threads per phase of the plain PPO loop: few while collecting, more in the update.

Collection runs forwards of ``n_envs`` rows between simulator steps, where a second torch thread only spins
beside the simulator (``TrainConfig.collect_torch_threads``); the update's minibatches use the threads it was
given (``TrainConfig.torch_threads``). The trained policy is the same for any collection threads (tested).
"""

from __future__ import annotations

import torch
from stable_baselines3.common.callbacks import BaseCallback

__all__ = ["TorchThreads"]


class TorchThreads(BaseCallback):
    """``collect_threads`` while collecting (and validating at a rollout's end), ``update_threads`` in the PPO
    update that follows. Last in a run's callback list, so a validation at a rollout's end runs with the
    collection's threads."""

    def __init__(self, collect_threads: int, update_threads: int) -> None:
        super().__init__()
        self.collect_threads, self.update_threads = collect_threads, update_threads

    def _on_rollout_start(self) -> None:
        torch.set_num_threads(self.collect_threads)

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        torch.set_num_threads(self.update_threads)
