"""The pipelined PPO's update process (marinabench.ppo_pipeline), on a small Gymnasium task.

The update of each rollout runs in a process of its own; the reference is the same loop with the
update in a thread (:class:`ThreadPipelinedPPO`), which shares the model's memory. Both must give the
same bits, and a failure of the process must surface in the caller, named.
"""

from __future__ import annotations

import os
import signal

import numba
import numpy as np
import pytest
from stable_baselines3.common.callbacks import BaseCallback

from marinabench.bench_train import policy_digest
from marinabench.ppo_pipeline import PipelinedPPO, ThreadPipelinedPPO, UpdateProcessError

SIZES = {"n_steps": 64, "batch_size": 32, "n_epochs": 4}


def _model(cls, seed: int = 0, **kwargs):
    return cls("MlpPolicy", "CartPole-v1", seed=seed, device="cpu", policy_kwargs={"net_arch": [16, 16]},
               **{**SIZES, **kwargs})


def test_update_process_gives_the_update_threads_bits():
    digests, n_updates, np_draws = {}, {}, {}
    for cls in (ThreadPipelinedPPO, PipelinedPPO):
        model = _model(cls, seed=3).learn(5 * SIZES["n_steps"])
        digests[cls.update_in] = policy_digest(model)
        n_updates[cls.update_in] = model._n_updates
        np_draws[cls.update_in] = np.random.random()  # noqa: NPY002 - where the updates left numpy's global RNG
        assert model.pipeline_stats["updates"] == 5 and model.pipeline_stats["update_cpu_s"] > 0
        # the optimizer the model saves holds the updates' state (Adam's step count per parameter)
        steps = {int(s["step"]) for s in model.policy.optimizer.state_dict()["state"].values()}
        assert steps == {5 * SIZES["n_epochs"] * SIZES["n_steps"] // SIZES["batch_size"]}
    assert digests["process"] == digests["thread"]
    assert n_updates["process"] == n_updates["thread"] == 5 * SIZES["n_epochs"]
    assert np_draws["process"] == np_draws["thread"]
    other_seed = policy_digest(_model(PipelinedPPO, seed=4).learn(5 * SIZES["n_steps"]))
    assert other_seed != digests["process"]  # the digest tells runs apart


def test_an_error_in_the_update_process_is_raised_with_its_traceback():
    model = _model(PipelinedPPO)
    model.clip_range = 0.2  # PPO.train calls it as a schedule: a TypeError in the update process
    with pytest.raises(UpdateProcessError, match="(?s)failed in its process.*TypeError") as err:
        model.learn(3 * SIZES["n_steps"])
    assert isinstance(err.value.__cause__, TypeError)


def test_a_dead_update_process_is_named():
    class Kill(BaseCallback):
        def _on_step(self) -> bool:
            if self.model.num_timesteps == SIZES["n_steps"] + 5:  # the first update is under way
                os.kill(self.model._pool.proc.pid, signal.SIGKILL)
            return True

    with pytest.raises(UpdateProcessError, match=r"exited unexpectedly \(exit code -9\)"):
        _model(PipelinedPPO).learn(3 * SIZES["n_steps"], callback=Kill())


@pytest.mark.skipif(numba.config.NUMBA_NUM_THREADS < 2, reason="needs numba threads >= 2")
def test_numba_kernels_run_on_one_thread_while_an_update_runs():
    """The update has its own core: this process's numba kernels drop to one thread while it runs and get
    every thread back once it is done (polled at each step) or joined (before the rollout-end callbacks)."""
    full = numba.config.NUMBA_NUM_THREADS
    numba.set_num_threads(full)
    seen, at_rollout_end = [], []

    class Record(BaseCallback):
        def _on_step(self) -> bool:
            seen.append((self.model.num_timesteps, numba.get_num_threads()))
            return True

        def _on_rollout_end(self) -> None:
            at_rollout_end.append(numba.get_num_threads())

    _model(PipelinedPPO, n_epochs=10).learn(3 * SIZES["n_steps"], callback=Record())
    first = [k for t, k in seen if t <= SIZES["n_steps"]]
    later = [k for t, k in seen if t > SIZES["n_steps"]]
    assert set(first) == {full}  # no update runs during the first rollout
    assert later[0] == 1 and set(later) <= {1, full}
    assert at_rollout_end == [full] * 3 and numba.get_num_threads() == full
    # the thread variant leaves them alone (its simulation runs in worker processes)
    seen.clear()
    _model(ThreadPipelinedPPO).learn(3 * SIZES["n_steps"], callback=Record())
    assert {k for _, k in seen} == {full}
