"""What every command shares: error translation, Ctrl-C handling and the common options.

Library errors (bad layouts, settings, files) become a one-line message and exit code 2
(:func:`translate_errors`, :class:`InputError`); Ctrl-C becomes one line and exit code 130
(:func:`on_interrupt`).
"""

from __future__ import annotations

import functools
import pickle
import signal
import sys
import threading
import zipfile
from pathlib import Path

import click

from marinabench.core.io import Interrupted
from marinabench.core.settings import ConfigError


class InputError(click.ClickException):
    """Bad input (file, field or value): message and exit code 2."""

    exit_code = 2


EXPECTED_ERRORS = (ConfigError, OSError, EOFError, pickle.UnpicklingError, zipfile.BadZipFile)
"""Failures of input or output files (OSError covers permission, missing file, not a directory...)."""


def _is_expected(exc: BaseException) -> bool:
    if isinstance(exc, EXPECTED_ERRORS):
        return True
    pa, schema = sys.modules.get("pyarrow"), sys.modules.get("marinabench.core.schema")  # loaded if raised
    return (pa is not None and isinstance(exc, pa.ArrowInvalid)) or (
        schema is not None and isinstance(exc, schema.SchemaError))


def error_line(exc: BaseException) -> str:
    """One line for an expected failure, naming the file where the exception knows it."""
    if isinstance(exc, FileExistsError) and exc.filename is not None and Path(exc.filename).is_file():
        text = f"{exc.filename}: is a file, not a folder"  # e.g. --out below a file
    elif isinstance(exc, OSError) and exc.filename is not None:
        text = f"{exc.filename}: {exc.strerror or type(exc).__name__}"
        if exc.filename2 is not None:
            text += f" -> {exc.filename2}"
    else:
        text = str(exc) or type(exc).__name__
    text = " ".join(line.strip() for line in text.splitlines() if line.strip())
    return text.removeprefix("Error: ")  # click adds its own "Error: "


def translate_errors(func):
    """Turn expected library and file errors into :class:`InputError`: one line, exit code 2."""

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        try:
            return func(*args, **kwargs)
        except Exception as exc:
            if not _is_expected(exc):
                raise
            raise InputError(error_line(exc)) from None

    return wrapper


INTERRUPTED_EXIT_CODE = 130
"""Exit code after Ctrl-C (128 + SIGINT), as a shell reports it."""

TERMINATED_EXIT_CODE = 143
"""Exit code after SIGTERM (128 + SIGTERM), as a shell reports it."""

STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)
"""Signals a long command stops on cleanly: Ctrl-C, and the polite kill of ``kill`` and job schedulers."""


def on_interrupt(fallback: str):
    """Ctrl-C or SIGTERM: stop the work (worker processes included), print one line (the command's
    own, else ``fallback``) and exit with code 130 (SIGINT) or 143 (SIGTERM).

    The first of these signals raises KeyboardInterrupt, so the cleanup that Ctrl-C runs (stopping
    the process pool, keeping finished chunks) runs for SIGTERM too; later ones are ignored while the
    command cleans up (the cleanup is bounded) and exits, so a second signal can neither hang it nor
    cut the message.
    """

    def decorate(func):
        @functools.wraps(func)
        def wrapper(*args, **kwargs):
            received = []

            def first_signal(signum, frame):
                for sig in STOP_SIGNALS:
                    signal.signal(sig, signal.SIG_IGN)
                received.append(signum)
                raise KeyboardInterrupt

            main_thread = threading.current_thread() is threading.main_thread()
            previous = {sig: signal.signal(sig, first_signal) for sig in STOP_SIGNALS} if main_thread else {}
            try:
                return func(*args, **kwargs)
            except Interrupted as exc:
                message = str(exc)
            except KeyboardInterrupt:
                message = fallback.format(**kwargs)
            finally:
                for sig, handler in previous.items():
                    if signal.getsignal(sig) is first_signal:
                        signal.signal(sig, handler)  # no signal came: as before
            click.echo(message, err=True)  # the stop signals stay ignored until the process exits
            sys.exit(TERMINATED_EXIT_CODE if received == [signal.SIGTERM] else INTERRUPTED_EXIT_CODE)

        return wrapper

    return decorate


class SeedRange(click.IntRange):
    """A ``--seed`` value: an integer from 0 to ``max_value``, checked while the options are parsed, so a bad
    seed is refused in one line (exit code 2) before any work starts or any file is written."""

    name = "seed"

    def __init__(self, max_value: int, why: str):
        super().__init__(min=0, max=max_value)
        self.why = why

    def convert(self, value, param, ctx):
        option = param.opts[0] if param is not None and param.opts else "seed"
        try:
            return super().convert(value, param, ctx)
        except click.BadParameter:
            raise InputError(f"{option} {value}: a seed is an integer from 0 to {self.max} ({self.why})") from None


EPISODE_SEED = SeedRange(2**63 - 1, "random streams are keyed by it and step logs store it as int64")
"""``compare --seed``, ``gen-routes --seed``."""

TRAINING_SEED = SeedRange(2**32 - 1, "numpy's global generator is seeded with it")
"""``train --seed``: PPO seeds numpy, torch and Python's generators with it."""


def layout_option(multiple: bool = False, default: str | None = None):
    """``--layout NAME|PATH`` (required unless it has a default; ``multiple``: repeatable)."""
    # Click >= 8.3 takes an explicit ``default=None`` as a value that satisfies ``required``: pass
    # a default only when there is one.
    extra = {} if default is None else {"default": default, "show_default": True}
    return click.option(
        "--layout", "layout", required=default is None, **extra,
        multiple=multiple, metavar="NAME|PATH",
        help="Layout name (looked up in ./layouts) or path to a layout YAML file"
        + (" (repeat for several)." if multiple else "."),
    )


def refuse_existing(path, overwrite: bool) -> None:
    """One-line refusal to replace an existing output file without ``--overwrite``."""
    if Path(path).exists() and not overwrite:
        raise InputError(f"{path} exists (pass --overwrite to replace it)")


def quiet_option():
    """``--quiet``: no progress bar."""
    return click.option("--quiet", is_flag=True, help="No progress bar.")


def overwrite_option():
    """``--overwrite``: replace existing output instead of refusing."""
    return click.option("--overwrite", is_flag=True, help="Replace existing output instead of refusing.")
