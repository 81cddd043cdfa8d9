"""Validation in a process of its own, beside a pipelined training run.

A paper run validates every 10⁶ steps on 200 routes: about 4 s of the training process's time, 20 times,
during which the collection stops and the update process has nothing to do. With ``pipeline_update``, on a
machine with a third core (``marinabench.training.ppo.VALIDATION_PROCESS_MIN_CORES``: on two cores it measured no gain), the
run hands each validation to :class:`ValidationProcess` instead and goes on collecting: at the
validation point the policy's weights and the observation statistics are copied and sent, the last-model
checkpoint is written as before and its bytes are kept as the candidate best model; the result comes back
a rollout or two later and is recorded then (``eval_log.csv``, ``eval/*`` logs, ``state.json``, and the
candidate written as ``best_model`` when it is the best so far).

The same numbers as validating in the training process: a validation is a pure function of the weights,
the observation statistics and the validation episodes (deterministic actions, keyed random streams), and
it draws from no generator training uses; the process runs the tracker's serial kernels (bit-identical to
the parallel ones) on one thread. Tested: a run with it gives the validation log and the models of a run
without it.

Failures are loud: an error in the validation process is raised in ``train`` with the child's traceback
(:class:`ValidationProcessError`), and a dead one is named with its exit code.
"""

from __future__ import annotations

import dataclasses
import time
from collections import deque

import cloudpickle
import torch

from marinabench.site.geo import World
from marinabench.training.accel.child_process import PipeChild, raise_error_reply, serve
from marinabench.training.accel.lean_forward import unchecked_distributions
from marinabench.training.validation import Evaluator

__all__ = ["ValidationProcess", "ValidationProcessError"]


class ValidationProcessError(RuntimeError):
    """The validation process failed or exited; the message carries its traceback or exit code."""


class _PolicyModel:
    """What the evaluator reads of an SB3 model: ``predict`` (SB3's ``model.predict`` is the policy's) and the
    spaces."""

    def __init__(self, policy) -> None:
        self.policy = policy
        self.observation_space = policy.observation_space
        self.action_space = policy.action_space

    def predict(self, observation, state=None, episode_start=None, deterministic=False):
        return self.policy.predict(observation, state, episode_start, deterministic)


def _validation_main(conn) -> None:
    """The validation process: build the evaluator and the policy once, then validate each state sent."""
    torch.set_num_threads(1)
    held = {}

    def handle(msg):
        if msg[0] == "setup":
            layout, routes, cfg, policy = cloudpickle.loads(msg[1])
            cfg = dataclasses.replace(cfg, tracker_parallel=False)  # serial kernels: the same bits, one core
            held["evaluator"], held["model"] = Evaluator(World.load(layout), routes, cfg), _PolicyModel(policy)
            return None
        _, timesteps, policy_state, obs_rms, clip_obs = msg
        model = held["model"]
        model.policy.load_state_dict(policy_state)
        wall0 = time.perf_counter()
        with unchecked_distributions():  # as train validates (the same bits)
            res = held["evaluator"](model, obs_rms, clip_obs)
        res["eval_wall_s"] = time.perf_counter() - wall0
        res["timesteps"] = timesteps
        return ("done", res)

    serve(conn, handle)


class ValidationProcess(PipeChild):
    """Validations in their own process, results in submission order.

    ``submit`` sends one (the policy's state is copied at once); ``ready`` returns the results that are in,
    without waiting; ``drain`` waits for all. Each result comes back with the ``token`` given at its submit
    (the caller's candidate checkpoint).
    """

    def __init__(self, layout: str, routes: str, cfg, policy) -> None:
        super().__init__(_validation_main, "validation", ValidationProcessError,
                         setup=cloudpickle.dumps((str(layout), str(routes), cfg, policy)))
        self.pending: deque = deque()
        self.busy_s = 0.0
        """Seconds the validation process spent validating (the results' ``eval_wall_s``)."""

    def submit(self, timesteps: int, policy, obs_rms, clip_obs: float, token=None) -> None:
        """Validate ``policy``'s current weights with ``obs_rms``, both copied now, so training can go on. The
        weights are cloned: torch pickles a tensor for another process as a handle to shared memory, not its
        values, so the live parameters would be validated as the next update changes them (``obs_rms``'s numpy
        arrays are pickled by value)."""
        state = {k: v.detach().clone() for k, v in policy.state_dict().items()}
        self.send(("validate", int(timesteps), state, obs_rms, float(clip_obs)))
        self.pending.append(token)

    def _result(self) -> tuple[dict, object]:
        msg = self.receive()
        raise_error_reply(msg, ValidationProcessError, "validation failed in its process")
        res = msg[1]
        self.busy_s += res["eval_wall_s"]
        return res, self.pending.popleft()

    def ready(self) -> list[tuple[dict, object]]:
        """The results that are in (each with its token), without waiting."""
        out = []
        while self.pending and self.conn.poll():
            out.append(self._result())
        return out

    def drain(self) -> list[tuple[dict, object]]:
        """Wait for every submitted validation; their results with their tokens."""
        out = []
        while self.pending:
            out.append(self._result())
        return out
