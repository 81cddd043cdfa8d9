"""Process pools that stop at once on Ctrl-C.

Workers ignore SIGINT (:func:`ignore_sigint` as, or inside, the pool initializer), so a Ctrl-C
reaches only the main process. The main process catches ``KeyboardInterrupt`` and calls
:func:`stop_pool`: queued work is cancelled, the workers are terminated (killed if they linger)
and every join is bounded, so neither the first nor a second Ctrl-C can leave it waiting.
"""

from __future__ import annotations

import contextlib
import os
import signal
import threading
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures import process as cf_process

STOP_TIMEOUT_S = 3.0
"""How long :func:`stop_pool` waits for terminated workers before killing them."""


def ignore_sigint(*_args) -> None:
    """Pool initializer: this worker ignores Ctrl-C (the main process handles it)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


class sigint_ignored:
    """Context manager: Ctrl-C is ignored inside (main thread only; a no-op elsewhere)."""

    def __enter__(self):
        self.old = None
        if threading.current_thread() is threading.main_thread():
            self.old = signal.signal(signal.SIGINT, signal.SIG_IGN)
        return self

    def __exit__(self, *exc):
        if self.old is not None:
            signal.signal(signal.SIGINT, self.old)
        return False


def stop_pool(pool: ProcessPoolExecutor, timeout_s: float = STOP_TIMEOUT_S) -> None:
    """Cancel ``pool``'s queued work and end its workers now; returns within about ``2 * timeout_s``."""
    with sigint_ignored():  # a second Ctrl-C must not interrupt the cleanup half-way
        procs = list((getattr(pool, "_processes", None) or {}).values())
        _quiet_wakeup(pool)
        pool.shutdown(wait=False, cancel_futures=True)
        for p in procs:
            p.terminate()
        for p in procs:
            p.join(timeout_s)
            if p.is_alive():
                p.kill()
                p.join(1.0)
        manager = getattr(pool, "_executor_manager_thread", None)
        if manager is not None:
            manager.join(timeout_s)
            if not manager.is_alive():
                _forget_wakeup(manager)


def _quiet_wakeup(pool: ProcessPoolExecutor) -> None:
    """Make the pool's wake-up pipe ignore a write after it was closed.

    At interpreter exit ``concurrent.futures.process`` writes to the wake-up pipe of every pool whose manager
    thread is still registered. If the manager had not ended within :func:`stop_pool`'s join (a loaded
    machine), that pipe may be closed by then, and CPython 3.11 prints an ``OSError: [Errno 9] Bad file
    descriptor`` traceback after our one-line message. 3.12 checks for a closed pipe itself; this does the same.
    """
    wakeup = getattr(pool, "_executor_manager_thread_wakeup", None)  # CPython's private attribute
    if wakeup is None or getattr(wakeup, "_quiet", False):
        return
    send = wakeup.wakeup

    def quiet_send() -> None:
        try:
            send()
        except (OSError, ValueError):  # closed pipe: the manager has nothing left to be woken for
            pass

    wakeup.wakeup, wakeup._quiet = quiet_send, True


def _forget_wakeup(manager: threading.Thread) -> None:
    """Drop a finished pool's entry from the interpreter-exit wake-up list.

    At exit, ``concurrent.futures.process`` writes to every registered pool's wake-up pipe; for a
    pool stopped by :func:`stop_pool` that pipe may already be closed, and the write prints an
    ``OSError: [Errno 9] Bad file descriptor`` traceback after our one-line message (seen under
    load). The manager thread has ended, so there is nothing left to wake.
    """
    wakeups = getattr(cf_process, "_threads_wakeups", None)  # CPython's private registry
    if wakeups is not None:
        wakeups.pop(manager, None)


# ----------------------------------------------------------------------------- worker processes
WORKER_START_METHOD = "forkserver"
"""Start method of :class:`MarinaWorkerVecEnv`'s workers: never a fork of the parent, which holds
torch/OpenMP threads. The fork server (one per process, started at the first worker env) is a
fresh single-threaded interpreter that imports this module once (:data:`WORKER_PRELOAD`); each
worker is a fork of it, so a second env's workers skip the imports (torch via SB3: seconds)."""


WORKER_THREAD_VARS = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "NUMBA_NUM_THREADS")
"""Set to 1 in the fork server's environment (so in every worker's, before any import): the workers
share the cores, none starts a thread pool. The fork server also starts with Ctrl-C ignored."""


@contextlib.contextmanager
def worker_environ():
    """:data:`WORKER_THREAD_VARS` = 1 in ``os.environ`` (inherited by a fork server started inside),
    restored on exit."""
    saved = {k: os.environ.get(k) for k in WORKER_THREAD_VARS}
    os.environ.update({k: "1" for k in WORKER_THREAD_VARS})
    try:
        yield
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


__all__ = ["ignore_sigint", "sigint_ignored", "stop_pool"]
