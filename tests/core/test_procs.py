"""stop_pool on Ctrl-C: the interpreter's exit must not print a traceback for a stopped pool; a worker ends
with its parent, however the parent died."""

from __future__ import annotations

import contextlib
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest


def test_exit_after_stop_pool_prints_no_traceback_when_the_wakeup_pipe_is_closed():
    """The race behind a flaky `gen-routes` Ctrl-C test: the pool's manager thread was still registered for
    the exit wake-up (it had not ended within stop_pool's join) and its pipe was closed by then. Simulated by
    re-registering the wake-up and closing its pipe once the manager has ended (deterministic: closing it under
    a live manager made the manager's own read fail, a race of the simulation); CPython 3.11 then wrote to it and printed
    ``OSError: [Errno 9] Bad file descriptor`` with a traceback (fails on the code before _quiet_wakeup)."""
    code = textwrap.dedent("""
        import time
        from concurrent.futures import ProcessPoolExecutor
        from concurrent.futures import process as cf_process
        from marinabench.core.procs import stop_pool

        pool = ProcessPoolExecutor(2)
        pool.submit(time.sleep, 30)
        time.sleep(0.5)
        manager, wakeup = pool._executor_manager_thread, pool._executor_manager_thread_wakeup
        stop_pool(pool, timeout_s=2.0)
        manager.join(30)  # no thread reads the pipe any more (closing it under a live manager is another race)
        cf_process._threads_wakeups[manager] = wakeup  # still registered at exit, as under load
        if wakeup._writer._handle is not None:  # the manager may have closed it on its way out
            wakeup._writer.close()
        wakeup._closed = False  # ... but not marked closed: the exit hook writes to the closed pipe
        print("stopped")
    """)
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0 and res.stdout.strip() == "stopped", res.stdout + res.stderr
    assert "Traceback" not in res.stderr and "Bad file descriptor" not in res.stderr, res.stderr


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads process states through /proc")
@pytest.mark.parametrize("use_prctl", [True, False])
def test_a_worker_ends_with_its_killed_parent(use_prctl):
    """die_with_parent: the kernel's parent-death signal (Linux prctl), or the watchdog thread that the
    platforms without prctl get (forced here with use_prctl=False); the parent dies by SIGKILL, so no
    handler of its own can stop the worker."""
    code = textwrap.dedent(f"""
        import multiprocessing as mp, os, time
        from marinabench.core.procs import die_with_parent

        def work(parent, ready):
            ready.put(die_with_parent(parent, use_prctl={use_prctl}, poll_s=0.1))
            time.sleep(120)

        if __name__ == "__main__":
            ready = mp.get_context("fork").Queue()
            child = mp.get_context("fork").Process(target=work, args=(os.getpid(), ready))
            child.start()
            print(child.pid, ready.get(timeout=60), flush=True)
            time.sleep(120)
    """)
    parent = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True, start_new_session=True)
    try:
        pid, how = parent.stdout.readline().split()
        assert how == ("prctl" if use_prctl and sys.platform.startswith("linux") else "watchdog")
        os.kill(parent.pid, signal.SIGKILL)
        parent.wait(timeout=30)
        deadline = time.monotonic() + 5.0
        while _alive(int(pid)) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not _alive(int(pid)), f"the worker (pid {pid}) outlived its parent"
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(parent.pid, signal.SIGKILL)
        parent.stdout.close()


def _alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False
