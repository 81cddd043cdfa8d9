"""The pipelined PPO's update process (marinabench.training.accel.ppo_pipeline), on a small Gymnasium task.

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

from marinabench.bench.train import policy_digest
from marinabench.training.accel.ppo_pipeline import (
    PipelinedPPO,
    ThreadPipelinedPPO,
    UpdateProcessError,
)

SIZES = {"n_steps": 64, "batch_size": 32, "n_epochs": 4}


def _model(cls, seed: int = 0, **kwargs):
    return cls("MlpPolicy", "CartPole-v1", seed=seed, device="cpu", policy_kwargs={"net_arch": [16, 16]},
               **{**SIZES, **kwargs})


def _adam_digest(model) -> str:
    import hashlib

    h = hashlib.sha256()
    for _, state in sorted(model.policy.optimizer.state_dict()["state"].items()):
        for key in ("exp_avg", "exp_avg_sq"):
            h.update(state[key].numpy().tobytes())
    return h.hexdigest()[:16]


class _KeepProcess(BaseCallback):
    """Keeps the update process (to check that it is gone after learn)."""

    def _on_step(self) -> bool:
        if getattr(self.model, "update_in", "") == "process" and hasattr(self.model, "_pool"):
            self.proc = self.model._pool.proc
        return True


def test_update_process_gives_the_update_threads_bits():
    digests, n_updates, np_draws, adam = {}, {}, {}, {}
    for cls in (ThreadPipelinedPPO, PipelinedPPO):
        keep = _KeepProcess()
        model = _model(cls, seed=3).learn(5 * SIZES["n_steps"], callback=keep)
        digests[cls.update_in] = policy_digest(model)
        adam[cls.update_in] = _adam_digest(model)  # Adam's moments: what a resumed run continues from
        n_updates[cls.update_in] = model._n_updates
        np_draws[cls.update_in] = np.random.random()  # noqa: NPY002 - where the updates left numpy's global RNG
        assert model.pipeline_stats["updates"] == 5 and model.pipeline_stats["update_cpu_s"] > 0
        # the optimizer the model saves holds the updates' state (Adam's step count per parameter)
        steps = {int(s["step"]) for s in model.policy.optimizer.state_dict()["state"].values()}
        assert steps == {5 * SIZES["n_epochs"] * SIZES["n_steps"] // SIZES["batch_size"]}
    assert not keep.proc.is_alive()  # the update process ends with learn
    assert digests["process"] == digests["thread"] and adam["process"] == adam["thread"]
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


def test_a_failed_start_of_the_update_process_raises_its_own_error(monkeypatch):
    def fail(self):
        raise RuntimeError("no process for you")

    monkeypatch.setattr(PipelinedPPO, "_update_runner", fail)
    with pytest.raises(RuntimeError, match="no process for you"):
        _model(PipelinedPPO).learn(SIZES["n_steps"])


def test_a_dead_update_process_is_named():
    """Killed during rollout 2: whether the first update was still running (the join finds the pipe closed)
    or already done (the next update cannot be sent), the error names the process and its exit code."""
    class Kill(BaseCallback):
        def _on_step(self) -> bool:
            if self.model.num_timesteps == SIZES["n_steps"] + 5:
                os.kill(self.model._pool.proc.pid, signal.SIGKILL)
            return True

    with pytest.raises(UpdateProcessError, match=r"exited unexpectedly \(exit code -9\)"):
        _model(PipelinedPPO).learn(3 * SIZES["n_steps"], callback=Kill())


def test_the_update_process_ignores_ctrl_c():
    """A Ctrl-C reaches every process of the terminal's group: the update process ignores it (the main
    process handles it and waits for the update), so the run goes on when the main process survives."""
    class Interrupt(BaseCallback):
        def _on_step(self) -> bool:
            if self.model.num_timesteps == SIZES["n_steps"] + 5:
                os.kill(self.model._pool.proc.pid, signal.SIGINT)
            return True

    model = _model(PipelinedPPO).learn(3 * SIZES["n_steps"], callback=Interrupt())
    assert model.pipeline_stats["updates"] == 3


def test_a_draw_from_numpys_global_rng_during_an_update_is_refused():
    """The update owns numpy's global RNG (SB3's minibatch permutations); a draw in the main process
    meanwhile would silently repeat the update's numbers, so the join refuses it."""
    class Draw(BaseCallback):
        def _on_step(self) -> bool:
            if self.model.num_timesteps == SIZES["n_steps"] + 5:
                np.random.random()  # noqa: NPY002 - the defect this test provokes
            return True

    with pytest.raises(UpdateProcessError, match="global RNG was drawn"):
        _model(PipelinedPPO).learn(3 * SIZES["n_steps"], callback=Draw())


def test_save_is_refused_while_an_update_runs(tmp_path):
    saved = []

    class Save(BaseCallback):
        def _on_step(self) -> bool:
            if self.model.num_timesteps == SIZES["n_steps"] + 1:  # just after the first update was sent
                with pytest.raises(RuntimeError, match="while an update runs"):
                    self.model.save(tmp_path / "m.zip")
                saved.append(True)
            return True

    model = _model(PipelinedPPO).learn(2 * SIZES["n_steps"], callback=Save())
    assert saved == [True]
    model.save(tmp_path / "m.zip")  # after learn: fine
    assert (tmp_path / "m.zip").exists()


@pytest.mark.skipif(numba.config.NUMBA_NUM_THREADS < 2, reason="needs numba threads >= 2")
def test_numba_kernels_run_on_one_thread_while_an_update_runs():
    """The update has its own core: this process's numba kernels drop to one thread while it runs and get
    every thread back once it is done (polled at each step) or joined (before the rollout-end callbacks).
    Only once numba's parallel layer runs (a run without parallel kernels does not start it)."""
    from numba.np.ufunc import parallel

    from marinabench.training.accel.numba_threads import prefer_tbb

    prefer_tbb()  # starts the layer as train --tracker-parallel does (TBB where installed)
    full = numba.config.NUMBA_NUM_THREADS
    numba.set_num_threads(full)
    assert parallel._is_initialized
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
    assert 1 in later and set(later) <= {1, full}
    assert at_rollout_end == [full] * 3 and numba.get_num_threads() == full


def test_a_pipelined_run_without_parallel_kernels_leaves_numbas_layer_off():
    """Asking numba for its thread count starts its threading layer (OpenMP by default), after which TBB
    cannot be chosen: the pipeline only switches threads once the layer runs. In a fresh process."""
    import subprocess
    import sys

    code = ("from marinabench.training.accel.ppo_pipeline import PipelinedPPO\n"
            "from numba.np.ufunc import parallel\n"
            "PipelinedPPO('MlpPolicy', 'CartPole-v1', n_steps=64, batch_size=32, n_epochs=1, device='cpu').learn(128)\n"
            "print('layer started:', parallel._is_initialized)\n")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    assert "layer started: False" in res.stdout, res.stdout


def test_train_cli_refuses_torch_threads_with_the_pipeline(tmp_path):
    from click.testing import CliRunner

    from marinabench.cli import main

    res = CliRunner().invoke(main, ["train", "--layout", "nominal", "--routes", str(tmp_path), "--config", "quick",
                                    "--pipeline", "--torch-threads", "2", "--out", str(tmp_path / "r")])
    assert res.exit_code == 2 and "runs torch on 1 thread" in res.output and "--no-pipeline" in res.output, res.output
    assert not (tmp_path / "r").exists()
