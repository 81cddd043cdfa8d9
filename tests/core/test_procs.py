"""stop_pool on Ctrl-C: the interpreter's exit must not print a traceback for a stopped pool."""

from __future__ import annotations

import subprocess
import sys
import textwrap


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
