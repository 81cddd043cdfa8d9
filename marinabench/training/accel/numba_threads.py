"""numba's threading layer for the tracker's parallel kernels (``TrackerConfig.parallel``).

numba's default layer here is OpenMP (the system's ``libgomp``), a second OpenMP runtime beside
torch's own: its idle threads spin between the simulator's parallel regions while torch infers and
updates. Intel TBB's layer composes with them better: in ``bench train`` runs on a 2-core
VM, the tracker's parallel kernels ran 0.94-1.24x (median 1.19x) the steps/s of the serial ones on TBB
and 0.96-1.07x on OpenMP. The ``tbb`` wheel (``pip install 'marinabench[speed]'``) puts
``libtbb.so.12`` in the environment's ``lib/``, which the loader does not search; :func:`choose_layer`
loads it from there so numba can use it, and :func:`prefer_tbb` starts the layer.
"""

from __future__ import annotations

import ctypes
import os
import sys
from importlib.metadata import PackageNotFoundError, distribution
from pathlib import Path

import numba
from numba.np.ufunc import parallel

__all__ = ["MIN_TBB_INTERFACE", "choose_layer", "parallel_threads", "prefer_tbb", "tbb_library"]

MIN_TBB_INTERFACE = 12060
"""The oldest TBB runtime interface numba's TBB layer accepts (``TBB_runtime_interface_version``)."""


def parallel_threads() -> int:
    """Threads numba's parallel kernels use in this process (``NUMBA_NUM_THREADS``, default the CPUs;
    read from the setting, which does not start the layer)."""
    return int(numba.config.NUMBA_NUM_THREADS)


def tbb_library() -> Path | None:
    """``libtbb.so.12`` of the ``tbb`` package installed in this environment, or None."""
    candidates = [Path(sys.prefix) / "lib" / "libtbb.so.12"]
    try:
        dist = distribution("tbb")
        candidates += [Path(dist.locate_file(f)) for f in (dist.files or []) if f.name == "libtbb.so.12"]
    except PackageNotFoundError:
        pass
    return next((p.resolve() for p in candidates if p.is_file()), None)


def choose_layer() -> str:
    """Ask numba for its TBB layer when a usable TBB is installed; returns the layer asked for.

    A ``NUMBA_THREADING_LAYER`` in the environment is the user's choice and is kept (its value is
    returned), and so is a layer numba has already started (its name is returned). Otherwise, with
    TBB found and new enough, it is loaded globally and numba's layer set to ``"tbb"``; without it,
    numba's ``"default"`` stays (OpenMP here). Nothing is started: see :func:`prefer_tbb`.
    """
    if os.environ.get("NUMBA_THREADING_LAYER"):
        return os.environ["NUMBA_THREADING_LAYER"]
    if parallel._is_initialized:
        return numba.threading_layer()
    lib = tbb_library()
    if lib is None:
        return str(numba.config.THREADING_LAYER)
    try:
        handle = ctypes.CDLL(str(lib), mode=ctypes.RTLD_GLOBAL)
        version = handle.TBB_runtime_interface_version()
    except (OSError, AttributeError):
        return str(numba.config.THREADING_LAYER)
    if version < MIN_TBB_INTERFACE:
        return str(numba.config.THREADING_LAYER)
    numba.config.THREADING_LAYER = "tbb"
    return "tbb"


def prefer_tbb() -> str:
    """:func:`choose_layer`, then start numba's threading layer now; returns the layer that runs.

    Starting it here fixes the choice (numba re-reads its settings when a ``NUMBA_*`` variable
    changes) and makes the returned name the layer the parallel kernels use, not a request. Call it
    only in a process that runs parallel kernels, before the first of them.
    """
    choose_layer()
    parallel._launch_threads()
    return numba.threading_layer()
