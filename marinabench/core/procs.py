"""Process pools that stop at once on Ctrl-C and whose workers never outlive the main process.

Workers ignore SIGINT (:func:`ignore_sigint` as, or inside, the pool initializer), so a Ctrl-C
reaches only the main process. The main process catches ``KeyboardInterrupt`` and calls
:func:`stop_pool`: queued work is cancelled, the workers are terminated (killed if they linger)
and every join is bounded, so neither the first nor a second Ctrl-C can leave it waiting.

A main process that ends without cleaning up (SIGKILL, an out-of-memory kill, a crash) runs no
handler, and a pool worker blocked on its task queue would wait for good, or finish the tasks it
had queued and write their files into a folder that another run may own by then.
:func:`die_with_parent` (:func:`pool_worker_init`, the pool initializer) ends each worker with its
parent: on Linux the kernel sends it SIGKILL when the parent dies (``prctl(PR_SET_PDEATHSIG)``);
elsewhere a watchdog thread polls the parent's pid every :data:`PARENT_POLL_S` and exits the worker
once it changed (the worker was re-parented).
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import signal
import sys
import threading
import time
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures import process as cf_process

STOP_TIMEOUT_S = 3.0
"""How long :func:`stop_pool` waits for terminated workers before killing them."""


def ignore_sigint(*_args) -> None:
    """Pool initializer: this worker ignores Ctrl-C (the main process handles it)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


PARENT_POLL_S = 0.5
"""How often the parent watchdog (platforms without ``prctl``) checks that the parent still lives."""

PARENT_GONE_EXIT_CODE = 70
"""Exit code of a worker the watchdog ended because its parent was gone."""

_PR_SET_PDEATHSIG = 1
"""``prctl`` option: the signal the kernel sends this process when its parent thread ends (Linux)."""


def _parent_death_signal() -> bool:
    """Ask the kernel for SIGKILL when the parent dies (Linux ``prctl``); False where that is not available."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        return libc.prctl(_PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0) == 0
    except (OSError, AttributeError):  # no libc or no prctl symbol
        return False


def _watch_parent(parent_pid: int, poll_s: float) -> None:
    while os.getppid() == parent_pid:
        time.sleep(poll_s)
    os._exit(PARENT_GONE_EXIT_CODE)  # no cleanup: the parent that owned this work is gone


def die_with_parent(parent_pid: int, use_prctl: bool = True, poll_s: float = PARENT_POLL_S) -> str:
    """End this process when ``parent_pid`` (its parent, as the parent saw itself) is gone, whatever ended it.

    ``prctl(PR_SET_PDEATHSIG, SIGKILL)`` on Linux (``use_prctl``), else a daemon thread that polls
    ``os.getppid()`` every ``poll_s`` and exits with :data:`PARENT_GONE_EXIT_CODE` once it changes. A
    parent that died before this call (the worker already re-parented) ends the worker at once. Returns
    the mechanism: ``"prctl"`` or ``"watchdog"``.
    """
    how = "prctl" if use_prctl and _parent_death_signal() else "watchdog"
    if os.getppid() != parent_pid:  # gone before the signal was armed: nobody will send it
        os._exit(PARENT_GONE_EXIT_CODE)
    if how == "watchdog":
        threading.Thread(target=_watch_parent, args=(parent_pid, poll_s), name="parent-watchdog",
                         daemon=True).start()
    return how


def pool_worker_init(parent_pid: int) -> None:
    """Pool initializer (``initargs=(os.getpid(),)``): Ctrl-C ignored (:func:`ignore_sigint`), SIGTERM and
    SIGHUP back to their defaults (a forked worker inherits the main process's handler, which would raise KeyboardInterrupt in it
    and print a traceback when :func:`stop_pool` terminates it), and the worker ends with its parent
    (:func:`die_with_parent`)."""
    ignore_sigint()
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    if hasattr(signal, "SIGHUP"):
        signal.signal(signal.SIGHUP, signal.SIG_DFL)
    die_with_parent(parent_pid)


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


__all__ = ["die_with_parent", "ignore_sigint", "pool_worker_init", "sigint_ignored", "stop_pool"]
