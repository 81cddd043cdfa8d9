"""Small I/O helpers shared by every command: atomic writes, checksums, folder locks, run metadata."""

from __future__ import annotations

import contextlib
import errno
import fcntl
import hashlib
import json
import os
import platform
import subprocess
import sys
import tempfile
from datetime import UTC, datetime
from importlib import metadata
from pathlib import Path

from marinabench.core.settings import ConfigError

#: Packages whose versions every manifest records.
RECORDED_PACKAGES = ("marinabench", "numpy", "scipy", "pandas", "pyarrow", "shapely", "pyproj",
                     "scikit-image", "numba", "gymnasium", "stable-baselines3", "torch", "statsmodels")


def atomic_write_bytes(path: str | Path, data: bytes, before_replace=None) -> None:
    """Write ``data`` to ``path`` via a temporary file in the same folder and a rename. ``before_replace``: called
    right before the rename (the data is on disk by then); if it raises, nothing is written."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp creates 0600; give the usual permissions
        if before_replace is not None:
            before_replace()
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write_json(path: str | Path, obj) -> None:
    """Atomically write ``obj`` as indented JSON."""
    atomic_write_bytes(path, (json.dumps(obj, indent=2, sort_keys=False) + "\n").encode())


def file_sha256(path: str | Path) -> str:
    """Hex SHA-256 of a file's bytes."""
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def resolve_recorded_path(path: str | None, folder: Path) -> Path | None:
    """A path recorded in a comparison's manifest: as written (relative to the working directory),
    else relative to the comparison ``folder``, one of its parents, or the source checkout."""
    if not path:
        return None
    p = Path(path)
    if p.exists():
        return p
    if not p.is_absolute():
        repo = Path(__file__).resolve().parents[1]  # a source checkout's root (layouts/, routes/)
        for base in (folder, *folder.resolve().parents, repo):
            if (base / p).exists():
                return base / p
    return None


def pick_recorded(value, options, what: str, folder, error: type[ConfigError] = ConfigError) -> str:
    """``value`` if it is one of a comparison's ``options`` (its layouts, selectors …), the only one
    if ``value`` is None; otherwise an ``error`` naming them (the option to pass is ``--{what}``)."""
    if value is None:
        if len(options) != 1:
            raise error(folder, "", f"several {what}s here ({', '.join(options)}): pass --{what}")
        return options[0]
    if value not in options:
        raise error(folder, "", f"no {what} {value!r} in this comparison ({', '.join(options)})")
    return value


LOCK_NAME = ".lock"
"""The lock file a command holds in its output folder (``compare``, ``train``)."""


class FolderInUseError(ConfigError):
    """Another process holds the output folder's lock (a ConfigError: one line, exit code 2)."""

    def __init__(self, folder: Path, pid: str, option: str):
        super().__init__(folder, "", "in use")
        self.folder, self.pid, self.option = folder, pid, option
        self.args = (f"{folder} is in use by another marinabench process (pid {pid}); "
                     f"wait for it or use another {option}",)

    def __reduce__(self):  # rebuilt from its own fields in another process (train --workers), not from args
        return type(self), (self.folder, self.pid, self.option)

    def __str__(self) -> str:
        return self.args[0]


class Interrupted(KeyboardInterrupt):
    """Ctrl-C, after the command cleaned up; ``str()`` says what was kept and how to resume."""


_HELD_LOCKS: set[int] = set()
"""File descriptors of the locks this process holds."""


def _close_inherited_locks() -> None:
    """In a forked child (a pool worker): drop the parent's lock descriptors, so the lock ends
    with the process that took it, not with the last of its orphaned workers."""
    for fd in list(_HELD_LOCKS):
        with contextlib.suppress(OSError):
            os.close(fd)
    _HELD_LOCKS.clear()


os.register_at_fork(after_in_child=_close_inherited_locks)


@contextlib.contextmanager
def folder_lock(folder: str | Path, option: str = "--out"):
    """Hold an exclusive, non-blocking ``flock`` on ``folder/.lock`` (created with the folder).

    A second process is refused at once with :class:`FolderInUseError` naming the holder's pid.
    The lock goes with the process (also when it is killed); the file itself stays, unless the
    folder was created here and holds nothing else at the end (a refused command leaves no folder).
    """
    folder = Path(folder)
    created = not folder.exists()
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd = os.open(folder / LOCK_NAME, os.O_RDWR | os.O_CREAT, 0o666)
    except PermissionError as exc:
        raise ConfigError(folder, "", f"cannot write here ({exc.strerror.lower()})") from None
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as exc:
            if exc.errno not in (errno.EWOULDBLOCK, errno.EACCES):
                raise
            pid = os.pread(fd, 32, 0).decode(errors="replace").strip() or "?"
            raise FolderInUseError(folder, pid, option) from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        _HELD_LOCKS.add(fd)
        yield
    finally:
        _HELD_LOCKS.discard(fd)
        if created and [p.name for p in folder.iterdir()] == [LOCK_NAME]:
            (folder / LOCK_NAME).unlink(missing_ok=True)
            folder.rmdir()
        os.close(fd)  # releases the flock


def git_commit() -> str | None:
    """The commit of the package's code, with '-dirty' when tracked files of the package
    (``marinabench/``) have uncommitted changes; None outside git.

    Only the code counts: a run's other inputs (layouts, routes, settings, policies) are recorded
    with their checksums, and a tree whose only changes are results just written (a report, a
    manifest) still runs the committed code.
    """
    out = _package_git("rev-parse", "HEAD")
    changes = package_changes()
    if out is None or changes is None:
        return None
    return out.strip() + ("-dirty" if changes else "")


def _package_git(*args: str) -> str | None:
    """``git ARGS`` run in the package folder (its stdout), None outside git or when git fails."""
    try:
        return subprocess.run(["git", *args], cwd=Path(__file__).resolve().parents[1], capture_output=True,
                              text=True, timeout=5, check=True).stdout
    except (OSError, subprocess.SubprocessError):
        return None


def repository_root() -> Path | None:
    """The root of the git working tree the package runs from, None outside git."""
    out = _package_git("rev-parse", "--show-toplevel")
    return Path(out.strip()) if out else None


def package_changes() -> list[str] | None:
    """Tracked files of the package (``marinabench/``) with uncommitted changes, as git names them
    (relative to the repository root); [] for a clean package, None outside git."""
    out = _package_git("status", "--porcelain", "--untracked-files=no", "--", ".")
    if out is None:
        return None
    return [line[3:].strip() for line in out.splitlines() if line.strip()]


def package_versions() -> dict[str, str | None]:
    """Installed versions of :data:`RECORDED_PACKAGES` (None when absent)."""
    out = {}
    for name in RECORDED_PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = None
    return out


def machine_info() -> dict:
    """The machine running the command, now: platform, CPU model, core count and load average (1, 5, 15 min)."""
    model = platform.processor() or None
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        load = [round(x, 2) for x in os.getloadavg()]
    except (OSError, AttributeError):
        load = None
    return {"platform": platform.platform(), "cpu_model": model, "cpu_count": os.cpu_count(),
            "load_average": load}


def run_metadata() -> dict:
    """Provenance for a manifest: time, command line, machine (with its load average when the
    manifest is written), versions, git commit."""
    return {
        "created_utc": datetime.now(UTC).isoformat(timespec="seconds"),
        "command": " ".join([Path(sys.argv[0]).name, *sys.argv[1:]]),
        "python": platform.python_version(),
        **machine_info(),
        "packages": package_versions(),
        "git_commit": git_commit(),
    }
