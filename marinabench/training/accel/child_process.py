"""A helper process the training process talks to over a pipe: the PPO update's (:mod:`~marinabench.training.accel.ppo_pipeline`)
and the validations' (:mod:`~marinabench.training.accel.validation_process`).

Started by the fork server as the simulation workers are (one thread per maths library, Ctrl-C ignored: the
main process handles it), it serves one message at a time (:func:`serve`); an exception in it comes back as an
error reply that the main process raises with the child's traceback (:func:`raise_error_reply`), and a dead
child is named with its exit code (:meth:`PipeChild.exited`).
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import pickle
import signal
import traceback

from marinabench.core.procs import WORKER_START_METHOD, sigint_ignored, worker_environ
from marinabench.envs.marina import WORKER_PRELOAD

__all__ = ["PipeChild", "raise_error_reply", "serve"]


def serve(conn, handle) -> None:
    """The child's loop: each message but ``("stop",)`` goes to ``handle(msg)``, whose reply (unless None) is sent
    back; an exception becomes the reply ``("error", pickled exception or None, traceback)``. Ends on "stop"
    or when the parent is gone."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the main process's
    while True:
        try:
            msg = conn.recv()
        except EOFError:  # the parent is gone
            return
        if msg[0] == "stop":
            return
        try:
            reply = handle(msg)
            if reply is not None:
                conn.send(reply)
        except Exception as exc:  # noqa: BLE001 - handed to the parent, which raises it
            try:
                payload = pickle.dumps(exc)
            except Exception:  # noqa: BLE001
                payload = None
            with contextlib.suppress(OSError):  # the parent may be gone
                conn.send(("error", payload, traceback.format_exc()))


def raise_error_reply(msg: tuple, error_cls: type[Exception], what: str) -> None:
    """Raise ``error_cls("{what}:\\n{child's traceback}")`` from the child's exception if ``msg`` is an error
    reply; else nothing."""
    if msg[0] != "error":
        return
    _, payload, tb = msg
    try:
        cause = pickle.loads(payload) if payload is not None else None
    except Exception:  # noqa: BLE001 - an exception that pickles but does not unpickle
        cause = None
    raise error_cls(f"{what}:\n{tb}") from cause


class PipeChild:
    """The main process's end: the child process running ``target(conn)`` (usually through :func:`serve`) and
    the pipe to it. ``error_cls`` and ``name`` word the errors: "the NAME process exited unexpectedly".
    ``setup``: sent first as ``("setup", setup)`` (the child is closed if that fails). A context manager."""

    def __init__(self, target, name: str, error_cls: type[Exception], setup: bytes | None = None) -> None:
        self.name, self.error_cls = name, error_cls
        ctx = mp.get_context(WORKER_START_METHOD)
        ctx.set_forkserver_preload(WORKER_PRELOAD)
        self.conn, child = ctx.Pipe()
        with worker_environ(), sigint_ignored():
            self.proc = ctx.Process(target=target, args=(child,), name=name.replace(" ", "-"), daemon=True)
            self.proc.start()
        child.close()
        if setup is not None:
            try:
                self.send(("setup", setup))
            except BaseException:
                self.close()
                raise

    def exited(self) -> Exception:
        """The error for a child that is gone (its exit code)."""
        self.proc.join(1.0)
        return self.error_cls(f"the {self.name} process exited unexpectedly (exit code {self.proc.exitcode})")

    def send(self, msg) -> None:
        try:
            self.conn.send(msg)
        except OSError:  # a broken pipe: the process is gone
            raise self.exited() from None

    def receive(self):
        try:
            return self.conn.recv()
        except (EOFError, OSError):
            raise self.exited() from None

    def close(self) -> None:
        """Ask the child to stop; terminate it if it lingers."""
        with contextlib.suppress(OSError):
            self.conn.send(("stop",))
        self.proc.join(3.0)
        if self.proc.is_alive():
            self.proc.terminate()
            self.proc.join(3.0)
        self.conn.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()
