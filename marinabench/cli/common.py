"""What every command shares: error translation, Ctrl-C handling and the common options.

Library errors (bad layouts, settings, files) become a one-line message and exit code 2
(:func:`translate_errors`, :class:`InputError`); Ctrl-C becomes one line and exit code 130
(:func:`on_interrupt`). An option that was renamed keeps its old spelling as a hidden alias
(:func:`option` with ``old=``, :class:`RenamedOption`).
"""

from __future__ import annotations

import functools
import pickle
import signal
import sys
import threading
import zipfile
from collections.abc import Sequence
from pathlib import Path

import click

from marinabench.core.io import Interrupted, package_changes, repository_root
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

STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM, *([signal.SIGHUP] if hasattr(signal, "SIGHUP") else []))
"""Signals a long command stops on cleanly: Ctrl-C, the polite kill of ``kill`` and job schedulers, and the
hangup of a closed terminal or SSH connection."""


def on_interrupt(fallback: str):
    """Ctrl-C, SIGTERM or SIGHUP: stop the work (worker processes included), print one line (the
    command's own, else ``fallback``) and exit with code 128 + the signal's number, as a shell reports
    it (130 for SIGINT, 143 for SIGTERM, 129 for SIGHUP).

    The first of these signals raises KeyboardInterrupt, so the cleanup that Ctrl-C runs (stopping
    the process pool, keeping finished chunks) runs for SIGTERM and SIGHUP too; later ones are ignored while the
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
            sys.exit(128 + received[0] if received else INTERRUPTED_EXIT_CODE)

        return wrapper

    return decorate


class RenamedOption(click.Option):
    """A click option that also answers to its old spellings (``old_names``), hidden from ``--help``.

    An old spelling parses exactly as the canonical one (same type, checks and destination) and prints
    one line on stderr, ``note: --jobs is deprecated; use --workers``. Each old spelling is given to the
    parser under its own destination, so the option knows which spelling the user typed; the option's
    ``opts`` (what ``--help`` and error messages show) hold the canonical spellings only. Giving an old
    and the canonical spelling together is refused (for a repeatable option their values are joined).
    """

    def __init__(self, *args, old_names: Sequence[str] = (), **kwargs):
        super().__init__(*args, **kwargs)
        self.old_names = tuple(old_names)
        for old in self.old_names:
            if not old.startswith("--") or old in self.opts or old in self.secondary_opts:
                raise ValueError(f"{self.opts[0]}: bad old spelling {old!r}")

    def _old_dest(self, old: str) -> str:
        return f"{self.name}\0{old}"  # a parser destination no parameter name can take

    def add_to_parser(self, parser, ctx: click.Context) -> None:
        super().add_to_parser(parser, ctx)
        canonical = self.opts, self.secondary_opts, self.name
        try:
            for old in self.old_names:  # the same action and constant as the canonical spelling
                self.opts, self.secondary_opts, self.name = [old], [], self._old_dest(old)
                super().add_to_parser(parser, ctx)
        finally:
            self.opts, self.secondary_opts, self.name = canonical

    def consume_value(self, ctx: click.Context, opts):
        used = [old for old in self.old_names if self._old_dest(old) in opts]
        if not used:
            return super().consume_value(ctx, opts)
        new = self.opts[0]
        if not ctx.resilient_parsing:
            for old in used:
                click.echo(f"note: {old} is deprecated; use {new}", err=True)
        if self.multiple:
            value = [v for dest in (*map(self._old_dest, used), self.name) for v in opts.get(dest, ())]
        elif len(used) > 1 or self.name in opts:
            given = ", ".join([*used, *([new] if self.name in opts else [])])
            raise click.UsageError(f"{given}: one option under several names; give {new} once", ctx=ctx)
        else:
            value = opts[self._old_dest(used[0])]
        return super().consume_value(ctx, {**opts, self.name: value})


def option(*param_decls: str, old: Sequence[str] = (), **attrs):
    """``click.option``, and with ``old`` the option's former spellings as hidden, deprecated aliases
    (:class:`RenamedOption`): ``option("--workers", old=["--jobs"], ...)``."""
    if not old:
        return click.option(*param_decls, **attrs)
    return click.option(*param_decls, cls=RenamedOption, old_names=tuple(old), **attrs)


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


def allow_dirty_option():
    """``--allow-dirty``: write into results/ although the package has uncommitted changes."""
    return click.option("--allow-dirty", is_flag=True,
                        help="Write into results/ even though the package (marinabench/) has uncommitted changes "
                             "(the manifest's commit then ends in -dirty).")


def refuse_dirty_results(out_dir, allow_dirty: bool) -> None:
    """Refuse (exit 2) to write into the repository's ``results/`` from a tree whose package has
    uncommitted changes, unless ``allow_dirty``: a committed result must come from a commit."""
    root = repository_root()
    if allow_dirty or root is None or not Path(out_dir).resolve().is_relative_to(root / "results"):
        return
    changed = package_changes()
    if changed:
        shown = ", ".join(changed[:3]) + (f" and {len(changed) - 3} more" if len(changed) > 3 else "")
        raise InputError(f"{out_dir}: refusing to write into results/ with uncommitted changes to the package "
                         f"({shown}); commit them, or pass --allow-dirty")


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
