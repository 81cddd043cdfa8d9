"""numba's cache keyed by the kernels' sources (marinabench.core.numba_cache): a helper's change reaches
the cached kernels that call it."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from marinabench.core import numba_cache as _numba_cache

HELPER = "from numba import njit\n\n@njit(cache=True, inline='always')\ndef value():\n    return {}\n"
KERNEL = "from numba import njit\nfrom .helper import value\n\n@njit(cache=True)\ndef kernel():\n    return value()\n"


def _package(tmp_path: Path) -> Path:
    pkg = tmp_path / "kpkg"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "helper.py").write_text(HELPER.format(1))
    (pkg / "kernel.py").write_text(KERNEL)
    return pkg


def _run_kernel(pkg: Path, keyed: bool) -> int:
    """kernel() in a fresh process, numba's cache keyed by the sources (as marinabench does) or numba's own."""
    setup = (f"from marinabench.core.numba_cache import cache_folder; os.environ['NUMBA_CACHE_DIR'] = "
             f"str(cache_folder(os.environ, pathlib.Path({str(pkg)!r})))") if keyed else "pass"
    code = textwrap.dedent(f"""
        import os, pathlib, sys
        {setup}
        sys.path.insert(0, {str(pkg.parent)!r})
        from kpkg.kernel import kernel
        print(kernel())
    """)
    env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", _numba_cache._MARK)}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
    return int(out.stdout.split()[-1])


@pytest.mark.parametrize("keyed", [False, True])
def test_a_helpers_change_reaches_the_cached_kernel_only_with_the_keyed_cache(tmp_path, keyed):
    pkg = _package(tmp_path)
    assert _run_kernel(pkg, keyed) == 1  # compiled and cached
    stamp = (pkg / "kernel.py").stat()
    (pkg / "helper.py").write_text(HELPER.format(2))  # kernel.py untouched: numba's own check passes
    assert (pkg / "kernel.py").stat().st_mtime_ns == stamp.st_mtime_ns
    # numba alone keeps the stale machine code (the hazard); keyed by the sources, the new helper runs
    assert _run_kernel(pkg, keyed) == (2 if keyed else 1)


def test_the_source_hash_follows_numba_modules_only(tmp_path):
    pkg = _package(tmp_path)
    (pkg / "plain.py").write_text("X = 1\n")
    h = _numba_cache.source_hash(pkg)
    (pkg / "plain.py").write_text("X = 2\n")  # no kernel in it: the same cache
    assert _numba_cache.source_hash(pkg) == h
    (pkg / "helper.py").write_text(HELPER.format(3))
    assert _numba_cache.source_hash(pkg) != h
    assert len(h) == 16


def test_the_folder_is_beside_the_sources_or_under_the_users_numba_cache_dir(tmp_path):
    pkg = _package(tmp_path)
    name = f"numba-{_numba_cache.source_hash(pkg)}"
    assert _numba_cache.cache_folder({}, pkg) == pkg / "__pycache__" / name
    user = tmp_path / "user-cache"
    assert _numba_cache.cache_folder({"NUMBA_CACHE_DIR": str(user)}, pkg) == user / "marinabench" / name
    assert (user / "marinabench" / name).is_dir()


def test_configure_sets_numba_and_children_keep_the_base_and_recheck_the_hash(tmp_path):
    env = {}
    chosen = _numba_cache.configure(env)
    assert Path(chosen).name == f"numba-{_numba_cache.source_hash()}"
    assert env["NUMBA_CACHE_DIR"] == env[_numba_cache._MARK] == chosen
    assert _numba_cache.configure(dict(env)) == chosen  # a child process: the same folder, not nested
    stale = str(tmp_path / "numba-0000000000000000")  # a parent that started before the sources changed
    child = {"NUMBA_CACHE_DIR": stale, _numba_cache._MARK: stale}
    assert _numba_cache.configure(child) == str(tmp_path / Path(chosen).name)
    import numba

    assert numba.config.CACHE_DIR == child["NUMBA_CACHE_DIR"]
    numba.config.CACHE_DIR = os.environ["NUMBA_CACHE_DIR"]  # this test process's own, as imported
