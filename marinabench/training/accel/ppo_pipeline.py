"""Pipelined PPO: the update of rollout k runs in its own process while rollout k+1 is collected.

:class:`PipelinedPPO` is SB3's PPO with a different ``learn`` loop (SB3's ``collect_rollouts``
and ``PPO.train`` are used unchanged)::

    collect R0 with θ0
    update on R0: θ0 → θ1   (update process)   |  collect R1 with θ0   (main thread)
    join; θ1 into the collection copy; rollout-end callbacks (validation sees θ1)
    update on R1: θ1 → θ2   (update process)   |  collect R2 with θ1
    ...

Rollout k+1 is collected by a frozen copy of the policy that collected rollout k: a policy lag
of one update. The PPO ratio uses the log-probabilities stored in the buffer (the behaviour
policy's), so the clipped objective is still the importance-weighted one; the first minibatch of an
update starts with the KL of one update already behind it, which ``target_kl`` counts (no early
stop in either loop over the first 6 paper-size updates: 200 of 200 gradient steps each).

The update process (:class:`_UpdateProcess`, started by the fork server like the simulation
workers) gets the policy and optimizer once per ``learn`` call; each update it gets the rollout
buffer's arrays, ``ent_coef``, the progress, ``_n_updates`` and numpy's global RNG state (the
minibatch permutations), runs ``PPO.train`` on one torch thread and sends back the policy's and
optimizer's states, its log records, ``_n_updates`` and the RNG state; the join loads them into
the live policy and the model, in the main thread. The main thread meanwhile acts with the copy
(``model.policy`` is the copy while an update runs), fills the other buffer and updates
VecNormalize's ``obs_rms``. The global numpy RNG is drawn only by the update and the torch RNG
(action sampling) only by collection, so a run is deterministic for a seed whatever the timing,
and :class:`ThreadPipelinedPPO` (the update in a thread of this process, sharing the model's
memory) gives the same bits: the reference the process is tested against.

While an update runs, numba's parallel kernels in the main process (the tracker's, with
``tracker_parallel``) run on one thread, since the update has the other core; at the first
collection step after it is done they get their threads back (bit-identical either way).

Why a process: the collecting thread holds the GIL most of the time (Python glue, SB3's
loop), so beside it an update thread took turns with it: an update minibatch took ~44 ms instead of
~10 and a 50-env step 11-15 ms instead of 7, and a thread-pipelined run was slower than the plain
loop unless the simulation went to worker processes, whose messages cost most of the gain. The
update's own process shares nothing with collection but the cores; on a 2-core Zen 3 EPYC VM
(`bench train --pipeline`, paper sizes, 6 rollouts) it trained 7,553 steps/s against 7,024 with
the update thread and its simulation worker (docs/performance.md).

A Ctrl-C while the main thread waits for an update is held until the update is in (seconds); one
during collection is raised at once, and the update running then is waited for before the
caller saves a checkpoint.

torch runs one intra-op thread while pipelined (set by the caller; ``train`` does, and the update
process sets its own): the update and collection each have a core of a 2-core machine.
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

import cloudpickle
import numba
import numpy as np
import torch
from numba.np.ufunc import parallel
from stable_baselines3 import PPO
from torch.distributions import Distribution

from marinabench.training.accel.child_process import PipeChild, raise_error_reply, serve

__all__ = ["PipelinedPPO", "ThreadPipelinedPPO", "UpdateProcessError"]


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
    """Logger stand-in for the update (thread or process): ``record`` calls kept, replayed after the join."""

    def __init__(self) -> None:
        self.calls: list[tuple] = []

    def record(self, key, value, exclude=None) -> None:
        self.calls.append((key, value, exclude))


class _UpdateView:
    """The model as ``PPO.train`` sees it in the update thread (the update process gets what it reads
    from the view, and its results are written into the view at the join).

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

    def __init__(self, callback, join, poll=None) -> None:
        self._callback = callback
        self._join = join
        self._poll = poll

    def on_step(self) -> bool:
        if self._poll is not None:
            self._poll()
        return self._callback.on_step()

    def on_rollout_end(self) -> None:
        self._join()
        self._callback.on_rollout_end()

    def __getattr__(self, name):
        return getattr(self._callback, name)


# ----------------------------------------------------------------------------- the update process
UPDATE_CONSTANTS = ("n_epochs", "batch_size", "clip_range", "clip_range_vf", "normalize_advantage", "vf_coef",
                    "max_grad_norm", "target_kl", "lr_schedule", "action_space", "verbose", "device")
"""The model attributes ``PPO.train`` reads that stay fixed over a ``learn`` call (sent to the update
process once, at its start: a callback that changed one mid-run would not reach the update, which
marinabench's callbacks never do); the ones that change per update (``ent_coef``, the progress,
``_n_updates``, the buffer) travel with each update."""


class _ChildModel:
    """What ``PPO.train`` sees in the update process: the policy, the constants and one update's inputs."""

    _update_learning_rate = PPO._update_learning_rate

    def __init__(self, policy, constants: dict) -> None:
        self.__dict__.update(constants, policy=policy)


def count_calls(obj, name: str) -> list[int]:
    """Count the calls of ``obj.name`` (on the instance) into the returned one-element list."""
    count, method = [0], getattr(obj, name)

    def counted(*args, **kwargs):
        count[0] += 1
        return method(*args, **kwargs)

    setattr(obj, name, counted)
    return count


def _update_process_main(conn) -> None:
    """The update process: receive the policy once, then run ``PPO.train`` on each rollout sent and send
    back the policy's and optimizer's states, the log records, ``_n_updates`` and numpy's global RNG state."""
    torch.set_num_threads(1)
    held = {}

    def handle(msg):
        if msg[0] == "setup":
            policy, constants, validate_args = cloudpickle.loads(msg[1])
            Distribution.set_default_validate_args(validate_args)  # the caller's (train: off; the same bits)
            held["model"] = _ChildModel(policy, constants)
            held["steps"] = count_calls(policy.optimizer, "step")  # gradient steps (target_kl may stop early)
            return None
        model, steps = held["model"], held["steps"]
        _, (buffer_cls, buffer_state), ent_coef, progress, n_updates, np_state = msg
        buffer = buffer_cls.__new__(buffer_cls)
        buffer.__dict__.update(buffer_state)
        np.random.set_state(np_state)  # noqa: NPY002 - SB3 draws from the global RNG
        model.rollout_buffer, model.ent_coef = buffer, ent_coef
        model._current_progress_remaining, model._n_updates = progress, n_updates
        model.logger = _Records()
        wall0, cpu0, steps[0] = time.perf_counter(), time.process_time(), 0
        PPO.train(model)
        wall_s, cpu_s = time.perf_counter() - wall0, time.process_time() - cpu0
        return ("done", model.policy.state_dict(), model.policy.optimizer.state_dict(), model.logger.calls,
                model._n_updates, np.random.get_state(), wall_s, cpu_s, steps[0])  # noqa: NPY002

    serve(conn, handle)  # Ctrl-C ignored: the main process's, which waits for this update


class UpdateProcessError(RuntimeError):
    """The update process failed or exited; the message carries its traceback or exit code."""


class _ProcessFuture:
    """The running update of an :class:`_UpdateProcess`, as a ``concurrent.futures.Future`` is used here."""

    def __init__(self, runner: _UpdateProcess, view: _UpdateView) -> None:
        self._runner, self._view, self._result = runner, view, None
        self.gradient_steps = 0
        """Optimizer steps the update made (known once it is done)."""

    def done(self) -> bool:
        return self._result is not None or self._runner.conn.poll()

    def result(self) -> tuple[float, float]:
        """Wait; then the live policy and its optimizer hold the update's result, numpy's global RNG
        is where the update left it, and the view holds the log records and ``_n_updates``."""
        if self._result is None:
            msg = self._runner.receive()
            raise_error_reply(msg, UpdateProcessError, "the PPO update failed in its process")
            _, policy_state, optimizer_state, records, n_updates, np_state, wall_s, cpu_s, steps = msg
            self.gradient_steps = steps
            view = self._view
            view.policy.load_state_dict(policy_state)
            view.policy.optimizer.load_state_dict(optimizer_state)
            view.logger.calls = records
            view._n_updates = n_updates
            now, sent = np.random.get_state(), self._runner.sent_np_state  # noqa: NPY002
            if not (np.array_equal(now[1], sent[1]) and now[2:] == sent[2:]):
                raise UpdateProcessError(
                    "numpy's global RNG was drawn in this process while the update ran in its process: the update "
                    "owns it (SB3's minibatch permutations), so that draw would repeat the update's numbers and the "
                    "run would differ from the thread version; use a numpy Generator for that draw")
            np.random.set_state(np_state)  # noqa: NPY002 - SB3 draws from the global RNG
            self._result = (wall_s, cpu_s)
        return self._result


class _UpdateProcess(PipeChild):
    """A process that runs the PPO updates on its own copy of the policy (used like a one-worker
    executor: ``submit`` returns a future). Started by the fork server as the simulation workers are,
    with Ctrl-C ignored (the main process handles it) and one torch thread."""

    def __init__(self, model) -> None:
        constants = {name: getattr(model, name) for name in UPDATE_CONSTANTS}
        super().__init__(_update_process_main, "PPO update", UpdateProcessError,
                         setup=cloudpickle.dumps((model.policy, constants, Distribution._validate_args)))

    def submit(self, _fn, view: _UpdateView) -> _ProcessFuture:
        buffer = view.rollout_buffer  # its data, without methods a profiler may have wrapped on the instance
        state = {k: v for k, v in vars(buffer).items() if not callable(v)}
        self.sent_np_state = np.random.get_state()  # noqa: NPY002
        self.send(("update", (type(buffer), state), view.ent_coef, view._current_progress_remaining,
                   view._model._n_updates, self.sent_np_state))
        return _ProcessFuture(self, view)


class PipelinedPPO(PPO):
    """PPO whose update of one rollout overlaps the collection of the next (policy lag 1).

    Same constructor, hyperparameters, callbacks, logs and checkpoints as ``PPO`` (a saved model
    loads as either class). The update runs in a process of its own (:class:`_UpdateProcess`), so
    the two phases never share the GIL; :class:`ThreadPipelinedPPO` runs it in a thread and gives the
    same bits (tested). While an update runs, numba's parallel kernels in this process run on one
    thread (the update has the other core); once it is done they get all their threads back
    (bit-identical either way). ``pipeline_stats`` sums the updates' own times: ``update_wall_s``,
    ``update_cpu_s`` (the update's CPU: its process's, or its thread's) and ``wait_s`` (the main
    thread waiting for them); the overlap achieved is ``update_wall_s - wait_s``.
    """

    update_in = "process"
    """Where the update runs: 'process' (this class) or 'thread' (:class:`ThreadPipelinedPPO`)."""

    def _setup_model(self) -> None:
        super()._setup_model()
        self.behaviour_policy = copy.deepcopy(self.policy)
        """Frozen copy that collects while the live policy is updated (weights synced at each join)."""
        self.spare_rollout_buffer = copy.deepcopy(self.rollout_buffer)
        """The second buffer: one is collected while the other is trained on."""
        self.pipeline_stats = {"updates": 0, "update_wall_s": 0.0, "update_cpu_s": 0.0, "wait_s": 0.0,
                               "process_gradient_steps": 0}
        self._update = None  # (future, view) of the running update
        self._numba_threads = None  # numba's thread count before the running update lowered it

    def _excluded_save_params(self) -> list[str]:
        return [*super()._excluded_save_params(), "behaviour_policy", "spare_rollout_buffer", "pipeline_stats",
                "_update", "_pool", "_live_policy", "_numba_threads"]

    @property
    def rollout_buffers(self) -> tuple:
        """Both rollout buffers (the one being collected is ``rollout_buffer``)."""
        return self.rollout_buffer, self.spare_rollout_buffer

    def _run_update(self, view: _UpdateView) -> tuple[float, float]:
        """``PPO.train`` on the view (update thread); its wall and thread CPU seconds."""
        wall0, cpu0 = time.perf_counter(), time.thread_time()
        PPO.train(view)
        return time.perf_counter() - wall0, time.thread_time() - cpu0

    def save(self, *args, **kwargs) -> None:
        """SB3's ``save``, refused while an update runs (``policy`` is then the frozen copy, whose optimizer
        and ``_n_updates`` are not the run's)."""
        if self._update is not None:
            raise RuntimeError("PipelinedPPO.save while an update runs: save at a rollout's end (after the join)")
        super().save(*args, **kwargs)

    def _update_runner(self):
        """The executor the updates run on, for one ``learn`` call."""
        if self.update_in == "thread":
            return ThreadPoolExecutor(1, thread_name_prefix="ppo-update")
        return _UpdateProcess(self)

    def _start_update(self, buffer) -> None:
        """Start the update on ``buffer``; a Ctrl-C meanwhile is held until the update is on record (so the
        caller's ``finally`` waits for it before a checkpoint)."""
        view = _UpdateView(self, policy=self._live_policy, rollout_buffer=buffer, ent_coef=self.ent_coef,
                           _current_progress_remaining=self._current_progress_remaining, logger=_Records())
        with _sigint_deferred():
            self.policy = self.behaviour_policy  # the main thread acts with the frozen copy meanwhile
            self._update = (self._pool.submit(self._run_update, view), view)
            if self.update_in == "process":
                self._numba_threads_while_updating()

    def _numba_threads_while_updating(self) -> None:
        """numba's kernels in this thread to one thread, if its parallel layer runs (asking would start it:
        a run without parallel kernels keeps it off, and TBB can still be chosen later)."""
        if not parallel._is_initialized:
            return
        self._numba_threads = numba.get_num_threads()
        numba.set_num_threads(1)

    @property
    def update_process_cpu_s(self) -> float | None:
        """CPU seconds of the update process over this model's ``learn`` calls; None with the update in a thread
        (its CPU is then this process's)."""
        return self.pipeline_stats["update_cpu_s"] if self.update_in == "process" else None

    def _restore_numba_threads(self) -> None:
        if self._numba_threads is not None:
            numba.set_num_threads(self._numba_threads)
            self._numba_threads = None

    def _poll_update(self) -> None:
        """At each collection step: once the running update is done, numba's kernels get their threads back."""
        if self._update is not None and self._numba_threads is not None and self._update[0].done():
            self._restore_numba_threads()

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
                self._restore_numba_threads()
            self.pipeline_stats["wait_s"] += time.perf_counter() - wall0
            view.commit()
            self.behaviour_policy.load_state_dict(self.policy.state_dict())
            self.pipeline_stats["updates"] += 1
            self.pipeline_stats["update_wall_s"] += wall_s
            self.pipeline_stats["update_cpu_s"] += cpu_s
            self.pipeline_stats["process_gradient_steps"] += getattr(future, "gradient_steps", 0)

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
        collect_callback = _JoinAtRolloutEnd(callback, self._join_update, self._poll_update)
        try:
            with self._update_runner() as self._pool:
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
        finally:  # (a failed start of the update process leaves no _pool: its own error is raised)
            self.__dict__.pop("_pool", None)
            self.__dict__.pop("_live_policy", None)
        callback.on_training_end()
        return self


class ThreadPipelinedPPO(PipelinedPPO):
    """:class:`PipelinedPPO` with the update in a thread of this process: the reference the update
    process is tested against (the same bits). Slower beside an in-process simulation, which holds the
    GIL (module docstring)."""

    update_in = "thread"
