"""The package's house rules, read from the source with ``ast`` (function-local imports included).

import-linter (``make lint``) holds the stage contracts; these tests hold what it cannot see: circles
between single modules through imports placed inside functions, what a function-local import may be
for, and the size limits. docs/architecture.md states the rules and why.
"""

from __future__ import annotations

import ast
from functools import cache
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[2] / "marinabench"

STAGES = ("core", "sensing", "site", "trackers", "sim", "envs", "selection", "evaluation", "analysis",
          "training", "bench", "cli")
"""Stage subpackages, bottom to top: an import may point down this list, never up."""

INDEPENDENT = {frozenset({"envs", "selection"})}
"""Stages on one floor that know nothing of each other."""

HEAVY_EXTERNAL = ("torch", "stable_baselines3", "matplotlib", "dask", "distributed", "stonesoup", "imageio",
                  "tensorboard", "rliable", "numba")
"""Optional or slow-to-import dependencies, the only reason to import inside a function (numba: a module
of kernels loads them from the cache at import, which ``marinabench --help`` should not wait for)."""

MAX_ROOT_MODULES = 5
MAX_MODULE_LINES = 800
MAX_FUNCTION_LINES = 80
MAX_KERNEL_LINES = 120
MAX_PARAMETERS = 12

LONG_KERNELS: dict[str, str] = {
    "marinabench.sim.features._token_observation_kernel":
        "one pass over slots and particles; split by sensor geometry it measured 2-3 % slower",
}
"""numba kernels allowed between MAX_FUNCTION_LINES and MAX_KERNEL_LINES lines, with the reason."""


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


@cache
def _modules() -> dict[str, Path]:
    return {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


@cache
def _tree(name: str) -> ast.Module:
    return ast.parse(_modules()[name].read_text(), filename=str(_modules()[name]))


def _resolve(name: str, node: ast.ImportFrom | ast.Import) -> list[str]:
    """The project modules ``node`` (in module ``name``) imports: a ``from pkg import mod`` names the module."""
    modules = _modules()
    if isinstance(node, ast.Import):
        targets = [a.name for a in node.names]
    else:
        if node.level:
            base = name.split(".")
            if not modules[name].name == "__init__.py":
                base = base[:-1]
            base = base[: len(base) - (node.level - 1)]
            module = ".".join(base + ([node.module] if node.module else []))
        else:
            module = node.module or ""
        targets = [f"{module}.{a.name}" if f"{module}.{a.name}" in modules else module for a in node.names]
    out = []
    for t in targets:
        while t not in modules and "." in t:
            t = t.rsplit(".", 1)[0]
        if t in modules and t != name and t.startswith("marinabench"):
            out.append(t)
    return out


def _function_nodes(tree: ast.Module):
    return [n for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))]


@cache
def _imports() -> dict[str, list[tuple[str, ast.AST, bool]]]:
    """Module -> [(imported project module, import node, inside a function)]."""
    out = {}
    for name in _modules():
        tree = _tree(name)
        local = {id(s) for f in _function_nodes(tree) for s in ast.walk(f) if isinstance(s, (ast.Import, ast.ImportFrom))}
        out[name] = [(t, n, id(n) in local) for n in ast.walk(tree) if isinstance(n, (ast.Import, ast.ImportFrom))
                     for t in _resolve(name, n)]
    return out


def _stage(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[1] in STAGES else None


def _circles(edges: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(edges.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(edges):
        if v not in index:
            visit(v)
    return out


def test_no_import_circle_between_modules():
    edges = {m: {t for t, _, _ in imps} for m, imps in _imports().items()}
    assert _circles(edges) == []


def test_circle_finder_finds_a_circle():
    assert _circles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


def test_imports_point_down_the_stages():
    up = []
    for module, imps in _imports().items():
        a = _stage(module)
        for target, node, _ in imps:
            b = _stage(target)
            if a is None or b is None or a == b:
                continue
            if STAGES.index(b) > STAGES.index(a) or frozenset({a, b}) in INDEPENDENT:
                up.append(f"{module}:{node.lineno} -> {target}")
    assert up == []


def _heavy_modules() -> set[str]:
    """Project modules whose import pulls in a heavy dependency at module level (directly or through others)."""
    direct = {}
    for name in _modules():
        tree = _tree(name)
        local = {id(s) for f in _function_nodes(tree) for s in ast.walk(f)}
        ext = set()
        for n in ast.walk(tree):
            if id(n) in local or not isinstance(n, (ast.Import, ast.ImportFrom)):
                continue
            names = [a.name for a in n.names] if isinstance(n, ast.Import) else [n.module or ""]
            ext |= {x.split(".")[0] for x in names}
        direct[name] = bool(ext & set(HEAVY_EXTERNAL))
    heavy = {m for m, h in direct.items() if h}
    top = {m: {t for t, _, loc in imps if not loc} for m, imps in _imports().items()}
    changed = True
    while changed:
        changed = False
        for m, ts in top.items():
            if m not in heavy and ts & heavy:
                heavy.add(m)
                changed = True
    return heavy


def _local_imports():
    """(module, import node, source lines) of every import inside a function, outside try/except (an
    optional dependency probed for) and ``if TYPE_CHECKING``."""
    for name in _modules():
        tree = _tree(name)
        guarded = {id(s) for n in ast.walk(tree) if isinstance(n, ast.Try)
                   or (isinstance(n, ast.If) and "TYPE_CHECKING" in ast.unparse(n.test)) for s in ast.walk(n)}
        lines = _modules()[name].read_text().splitlines()
        for f in _function_nodes(tree):
            for s in ast.walk(f):
                if isinstance(s, (ast.Import, ast.ImportFrom)) and id(s) not in guarded:
                    yield name, s, lines


def test_function_local_imports_are_for_heavy_dependencies_only():
    """An import inside a function is for an optional heavy dependency, never to dodge a circle or for
    a light one; it says which (a comment on its line)."""
    heavy = _heavy_modules()
    bad = set()
    for module, node, lines in _local_imports():
        project = _resolve(module, node)
        if project:
            ok = all(t in heavy for t in project)
        else:
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else [node.module or ""]
            ok = all(x.split(".")[0] in HEAVY_EXTERNAL for x in names)
        commented = "#" in lines[node.lineno - 1] or "#" in lines[node.end_lineno - 1] or \
            lines[node.lineno - 2].strip().startswith("#")
        if not (ok and commented):
            bad.add(f"{module}:{node.lineno}: {lines[node.lineno - 1].strip()}")
    assert sorted(bad) == []


def test_at_most_five_modules_at_the_package_root():
    root = [p.name for p in PACKAGE.glob("*.py")]
    assert len(root) <= MAX_ROOT_MODULES, root


def _is_numba_kernel(node: ast.FunctionDef) -> bool:
    return any("jit" in ast.unparse(d) or "intrinsic" in ast.unparse(d) for d in node.decorator_list)


def _n_parameters(node: ast.FunctionDef) -> int:
    a = node.args
    names = [x.arg for x in a.posonlyargs + a.args + a.kwonlyargs]
    n = len(names) + bool(a.vararg) + bool(a.kwarg)
    return n - (1 if names and names[0] in ("self", "cls") else 0)


def _functions():
    for name in _modules():
        for node in _function_nodes(_tree(name)):
            yield name, node


def test_module_sizes():
    long = {m: n for m, p in _modules().items() if (n := len(p.read_text().splitlines())) > MAX_MODULE_LINES}
    assert long == {}


def test_function_sizes():
    long = []
    for module, node in _functions():
        n = node.end_lineno - node.lineno + 1
        key = f"{module}.{node.name}"
        limit = MAX_KERNEL_LINES if (_is_numba_kernel(node) and key in LONG_KERNELS) else MAX_FUNCTION_LINES
        if n > limit:
            long.append(f"{key}: {n} lines")
    assert long == []


def test_parameter_counts_outside_numba_kernels():
    many = [f"{m}.{f.name}: {_n_parameters(f)}" for m, f in _functions()
            if not _is_numba_kernel(f) and _n_parameters(f) > MAX_PARAMETERS]
    assert many == []


def test_long_kernel_list_names_existing_kernels():
    """A kernel that got shorter or was renamed leaves the list (it documents real exceptions only)."""
    kernels = {f"{m}.{f.name}": f.end_lineno - f.lineno + 1 for m, f in _functions() if _is_numba_kernel(f)}
    stale = [k for k in LONG_KERNELS if kernels.get(k, 0) <= MAX_FUNCTION_LINES]
    assert stale == []


@pytest.mark.parametrize("source, expected", [
    ("def f():\n    import torch\n", 1),
    ("import os\n", 0),
])
def test_function_node_finder(source, expected):
    tree = ast.parse(source)
    local = [s for f in _function_nodes(tree) for s in ast.walk(f) if isinstance(s, ast.Import)]
    assert len(local) == expected


def test_training_reaches_accel_through_its_one_seam():
    """Training code outside ``training/accel`` imports the package's face only; bench may import it all."""
    seam = "marinabench.training.accel"
    bad = [f"{m}:{n.lineno} -> {t}" for m, imps in _imports().items() for t, n, _ in imps
           if t.startswith(seam + ".") and not m.startswith(seam) and not m.startswith("marinabench.bench")]
    assert bad == []


def test_accel_is_imported_by_training_and_bench_only():
    seam = "marinabench.training.accel"
    bad = [f"{m} -> {t}" for m, imps in _imports().items() for t, _, _ in imps
           if (t == seam or t.startswith(seam + ".")) and _stage(m) not in ("training", "bench")]
    assert bad == []
