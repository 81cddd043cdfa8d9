"""Pipelined PPO: the update of rollout k runs in a thread while rollout k+1 is collected.

:class:`PipelinedPPO` is SB3's PPO with a different ``learn`` loop (SB3's ``collect_rollouts``
and ``PPO.train`` are used unchanged)::

    collect R0 with θ0
    update on R0: θ0 → θ1   (thread)   |  collect R1 with θ0   (main thread)
    join; θ1 into the collection copy; rollout-end callbacks (validation sees θ1)
    update on R1: θ1 → θ2   (thread)   |  collect R2 with θ1
    ...

Rollout k+1 is collected by a frozen copy of the policy that collected rollout k: a policy lag
of one update. The PPO ratio uses the log-probabilities stored in the buffer (the behaviour
policy's), so the clipped objective is still the importance-weighted one; the first minibatch of an
update starts with the KL of one update already behind it, which ``target_kl`` counts (no early
stop in either loop over the first 6 paper-size updates: 200 of 200 gradient steps each).

Isolation: the update runs on an :class:`_UpdateView` of the model that owns the live policy, the
buffer being trained, ``ent_coef`` and the progress as they were at the start of the update, and a
logger that keeps its records; its writes (``_n_updates``) and records reach the model at the join,
in the main thread. The main thread meanwhile acts with the copy (``model.policy`` is the copy
while an update runs), fills the other buffer and updates VecNormalize's ``obs_rms``; neither
thread reads what the other writes. The global numpy RNG (minibatch permutations) is drawn only by
the update and the torch RNG (action sampling) only by collection, so a run is deterministic for a
seed whatever the thread timing.

When it pays: the overlap needs the collecting thread to leave the GIL most of the time. The
in-process MarinaVecEnv holds it (numba kernels without ``nogil``, Python glue): beside it, an
update minibatch step took ~44 ms instead of ~10 and a 50-env step 11-15 ms instead of 7, and a
pipelined paper-size run was slower than the plain loop (2 rollouts, quiet 2-core machine:
25.5-29.1 s vs 19.9 s). So ``train`` runs the simulation of a pipelined run in worker processes
(:func:`marinabench.train.simulation_workers`): the main thread then waits for the workers without
the GIL, and the overlap pays (`bench train`, paper sizes, 2-core VM, alternating rounds: 8.5-10.5 k
vs 4.5-8.8 k steps/s plain over 3 rollouts; 9.8 k at 5 rollouts, 87 % of the update overlapped).
Issue 14.

A Ctrl-C while the main thread waits for an update is held until the update is in (seconds); one
during collection is raised at once, and the update running then is waited for before the
caller saves a checkpoint.

torch runs one intra-op thread while pipelined (set by the caller; ``train`` does): the update
and collection each have a core of a 2-core machine, and ``torch.set_num_threads`` is
process-wide, so a per-phase setting cannot be made while the phases overlap.
"""

from __future__ import annotations

import contextlib
import copy
import inspect
import signal
import threading
import time
import types
from concurrent.futures import ThreadPoolExecutor

from stable_baselines3 import PPO

__all__ = ["PipelinedPPO"]


@contextlib.contextmanager
def _sigint_deferred():
    """A Ctrl-C inside is held and handed to the previous handler at the end (main thread only)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    held = []
    previous = signal.signal(signal.SIGINT, lambda signum, frame: held.append(signum))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
    if held and callable(previous):
        previous(signal.SIGINT, None)  # the default handler raises KeyboardInterrupt


class _Records:
    """Logger stand-in for the update thread: ``record`` calls kept, replayed after the join."""

    def __init__(self) -> None:
        self.calls: list[tuple] = []

    def record(self, key, value, exclude=None) -> None:
        self.calls.append((key, value, exclude))


class _UpdateView:
    """The model as ``PPO.train`` sees it in the update thread.

    Owns ``policy`` (the live one), ``rollout_buffer``, ``ent_coef``,
    ``_current_progress_remaining`` and ``logger``; other reads go to the model, except that the
    model class's methods are bound to the view (``_update_learning_rate`` reads the view's
    progress and logger); writes stay in the view until :meth:`commit`.
    """

    def __init__(self, model, **owned) -> None:
        self.__dict__.update(owned, _model=model, _written={})

    def __getattr__(self, name):
        model = self._model
        if name not in model.__dict__ and isinstance(inspect.getattr_static(type(model), name, None),
                                                     types.FunctionType):
            return getattr(type(model), name).__get__(self)
        return getattr(model, name)

    def __setattr__(self, name, value) -> None:
        self.__dict__[name] = value
        self._written[name] = value

    def commit(self) -> None:
        """Writes and log records into the model (main thread, after the join)."""
        for name, value in self._written.items():
            setattr(self._model, name, value)
        for key, value, exclude in self.logger.calls:
            self._model.logger.record(key, value, exclude=exclude)


class _JoinAtRolloutEnd:
    """The learn callback, with the running update joined before the rollout-end callbacks
    (validation and checkpoints see the updated policy)."""

    def __init__(self, callback, join) -> None:
        self._callback = callback
        self._join = join

    def on_rollout_end(self) -> None:
        self._join()
        self._callback.on_rollout_end()

    def __getattr__(self, name):
        return getattr(self._callback, name)


class PipelinedPPO(PPO):
    """PPO whose update of one rollout overlaps the collection of the next (policy lag 1).

    Same constructor, hyperparameters, callbacks, logs and checkpoints as ``PPO`` (a saved model
    loads as either class). ``pipeline_stats`` sums the updates' own times: ``update_wall_s``,
    ``update_cpu_s`` (the update thread's CPU) and ``wait_s`` (the main thread waiting for them);
    the overlap achieved is ``update_wall_s - wait_s``.
    """

    def _setup_model(self) -> None:
        super()._setup_model()
        self.behaviour_policy = copy.deepcopy(self.policy)
        """Frozen copy that collects while the live policy is updated (weights synced at each join)."""
        self.spare_rollout_buffer = copy.deepcopy(self.rollout_buffer)
        """The second buffer: one is collected while the other is trained on."""
        self.pipeline_stats = {"updates": 0, "update_wall_s": 0.0, "update_cpu_s": 0.0, "wait_s": 0.0}
        self._update = None  # (future, view) of the running update

    def _excluded_save_params(self) -> list[str]:
        return [*super()._excluded_save_params(), "behaviour_policy", "spare_rollout_buffer", "pipeline_stats",
                "_update", "_pool", "_live_policy"]

    @property
    def rollout_buffers(self) -> tuple:
        """Both rollout buffers (the one being collected is ``rollout_buffer``)."""
        return self.rollout_buffer, self.spare_rollout_buffer

    def _run_update(self, view: _UpdateView) -> tuple[float, float]:
        """``PPO.train`` on the view (update thread); its wall and thread CPU seconds."""
        wall0, cpu0 = time.perf_counter(), time.thread_time()
        PPO.train(view)
        return time.perf_counter() - wall0, time.thread_time() - cpu0

    def _start_update(self, buffer) -> None:
        view = _UpdateView(self, policy=self._live_policy, rollout_buffer=buffer, ent_coef=self.ent_coef,
                           _current_progress_remaining=self._current_progress_remaining, logger=_Records())
        self.policy = self.behaviour_policy  # the main thread acts with the frozen copy meanwhile
        self._update = (self._pool.submit(self._run_update, view), view)

    def _join_update(self) -> None:
        """Wait for the running update (if any); then ``policy`` is the live policy again and the copy
        holds its weights. A Ctrl-C meanwhile is raised once the update and this bookkeeping are done."""
        if self._update is None:
            self.policy = self._live_policy
            return
        wall0 = time.perf_counter()
        with _sigint_deferred():
            future, view = self._update
            try:
                wall_s, cpu_s = future.result()  # an exception of the update is raised here
            finally:
                self._update = None
                self.policy = self._live_policy
            self.pipeline_stats["wait_s"] += time.perf_counter() - wall0
            view.commit()
            self.behaviour_policy.load_state_dict(self.policy.state_dict())
            self.pipeline_stats["updates"] += 1
            self.pipeline_stats["update_wall_s"] += wall_s
            self.pipeline_stats["update_cpu_s"] += cpu_s

    def learn(self, total_timesteps: int, callback=None, log_interval: int = 1, tb_log_name: str = "PPO",
              reset_num_timesteps: bool = True, progress_bar: bool = False):
        """SB3's ``OnPolicyAlgorithm.learn`` with the update of each rollout overlapping the next
        collection (the last update is waited for before ``on_training_end``)."""
        iteration = 0
        total_timesteps, callback = self._setup_learn(total_timesteps, callback, reset_num_timesteps, tb_log_name,
                                                      progress_bar)
        callback.on_training_start(locals(), globals())
        assert self.env is not None
        self._live_policy = self.policy
        self.behaviour_policy.load_state_dict(self.policy.state_dict())
        collect_callback = _JoinAtRolloutEnd(callback, self._join_update)
        try:
            with ThreadPoolExecutor(1, thread_name_prefix="ppo-update") as self._pool:
                try:
                    while self.num_timesteps < total_timesteps:
                        # collect into the buffer the running update does not train on, with the copy
                        self.rollout_buffer, self.spare_rollout_buffer = self.spare_rollout_buffer, self.rollout_buffer
                        self.policy = self.behaviour_policy
                        continue_training = self.collect_rollouts(self.env, collect_callback, self.rollout_buffer,
                                                                  n_rollout_steps=self.n_steps)
                        self._join_update()  # done at the rollout's end, unless a callback stopped it early
                        if not continue_training:
                            break
                        iteration += 1
                        self._update_current_progress_remaining(self.num_timesteps, total_timesteps)
                        if log_interval is not None and iteration % log_interval == 0:
                            assert self.ep_info_buffer is not None
                            self.dump_logs(iteration)
                        self._start_update(self.rollout_buffer)
                finally:
                    self._join_update()  # the last update; on an error, the running one (then the error)
        finally:
            del self._pool, self._live_policy
        callback.on_training_end()
        return self
