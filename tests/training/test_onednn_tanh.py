"""oneDNN's tanh without its gathers (marinabench.training.accel.onednn_tanh): the same bits as oneDNN's fused Linear + tanh,
or not used at all."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch
from torch import nn

from marinabench.training.accel import onednn_tanh, update_kernels

pytestmark = pytest.mark.skipif(not update_kernels.onednn_available(), reason="this torch has no usable oneDNN")


@pytest.fixture(scope="module")
def table():
    if not onednn_tanh._wanted():
        pytest.skip("oneDNN's tanh does not gather on this CPU (AVX-512 or no AVX2): the fused call stays")
    found = onednn_tanh.verified()
    assert found is not None, "an AVX2 CPU with oneDNN: the table must be read and verified"
    return found


def _bits(a) -> np.ndarray:
    return np.asarray(a, dtype=np.float32).view(np.uint32)


def _mutated(table, interval=None, degree=None, linear_below=None, one_from=None) -> onednn_tanh.Table:
    coeffs = table.coeffs
    if interval is not None:
        coeffs[interval, degree] = np.nextafter(coeffs[interval, degree], np.float32(np.inf))
    return onednn_tanh.Table(coeffs, table.linear_below if linear_below is None else linear_below,
                             table.one_from if one_from is None else one_from)


def test_every_float_of_four_intervals_and_the_edges_give_onednns_bits(table):
    values = onednn_tanh.verification_values(table, whole_intervals=(2, 9, 20, 29))
    assert values.size > 3.3e7
    assert onednn_tanh.agrees(table, values)


def test_a_one_ulp_change_anywhere_that_matters_is_caught(table):
    """The checks can fail: a coefficient or a bound one ULP off changes outputs, and the check sees it. A degree-6
    coefficient one ULP off changes 3 of the interval's 4.2 million outputs: only a whole-interval comparison finds
    those, which is why a table is checked on every float of the polynomial range before it is cached."""
    sample = onednn_tanh.verification_values(table)
    assert not onednn_tanh.agrees(_mutated(table, interval=17, degree=1), sample)
    assert not onednn_tanh.agrees(_mutated(table, interval=25, degree=2), sample)
    assert not onednn_tanh.agrees(_mutated(table, linear_below=np.nextafter(table.linear_below, np.float32(1))), sample)
    assert not onednn_tanh.agrees(_mutated(table, one_from=np.nextafter(table.one_from, np.float32(0))), sample)
    high_degree = _mutated(table, interval=17, degree=6)
    assert not onednn_tanh.agrees(high_degree, onednn_tanh._interval_floats(17))


@pytest.mark.parametrize("n", [1, 7, 8, 9, 15, 16, 17, 1003])
def test_lengths_that_are_not_a_multiple_of_eight(table, n):
    x = np.random.default_rng(n).normal(0.0, 3.0, n).astype(np.float32)
    pre = onednn_tanh.fused_tanh(x, "none")
    assert np.array_equal(_bits(onednn_tanh.tanh_(pre.copy(), table)), _bits(onednn_tanh.fused_tanh(x)))


def test_special_values(table):
    x = np.array([0.0, -0.0, np.inf, -np.inf, np.nan, 3.4e38, -3.4e38, 1e-45, -1e-45], dtype=np.float32)
    y = onednn_tanh.tanh_(x.copy(), table)
    assert _bits(y[:2]).tolist() == _bits([0.0, -0.0]).tolist()  # tanh keeps the sign of zero
    assert y[2:4].tolist() == [1.0, -1.0] and np.isnan(y[4])
    assert y[5:7].tolist() == [1.0, -1.0] and y[7:].tolist() == x[7:].tolist()
    assert np.array_equal(_bits(y[2:]), _bits(onednn_tanh.fused_tanh(x[2:])))  # (oneDNN's Linear turns -0 into +0)


def test_close_to_tanh(table):
    x = np.linspace(-12, 12, 200_001, dtype=np.float32)
    ours = onednn_tanh.tanh_(x.copy(), table).astype(np.float64)
    assert np.max(np.abs(ours - np.tanh(x.astype(np.float64)))) < 3e-7


def _train_bits(steps: int = 4) -> str:
    """Parameter bytes after a few Adam steps of the paper's two MLPs on oneDNN (one torch thread)."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        torch.manual_seed(0)
        nets = [nn.Sequential(nn.Linear(56, 128), nn.Tanh(), nn.Linear(128, 128), nn.Tanh(), nn.Linear(128, n))
                for n in (5, 1)]
        for net in nets:
            update_kernels.install(net, "onednn")
        params = [p for net in nets for p in net.parameters()]
        opt = torch.optim.Adam(params, lr=1e-3)
        gen = torch.Generator().manual_seed(1)
        for _ in range(steps):
            x = torch.randn(600, 56, generator=gen) * 3
            loss = nets[0](x).logsumexp(1).mean() + nets[1](x).pow(2).mean()
            opt.zero_grad()
            loss.backward()
            opt.step()
        return b"".join(p.detach().numpy().tobytes() for p in params).hex()
    finally:
        torch.set_num_threads(threads)


def test_the_update_has_the_same_bits_with_and_without_it(table, monkeypatch):
    monkeypatch.setattr(update_kernels, "_SPLIT_TANH_SHAPES", {})
    split = _train_bits()
    assert update_kernels._SPLIT_TANH_SHAPES and all(update_kernels._SPLIT_TANH_SHAPES.values()), \
        "the split tanh must have run"
    monkeypatch.setattr(update_kernels, "_SPLIT_TANH_SHAPES", {})
    monkeypatch.setattr(onednn_tanh, "verified", lambda: None)
    fused = _train_bits()
    assert not any(update_kernels._SPLIT_TANH_SHAPES.values())
    assert split == fused


def test_a_table_that_differs_is_not_used_for_the_update(table, monkeypatch):
    """The per-shape check compares the split call with the fused one: a wrong table leaves the fused call."""
    bad = _mutated(table, interval=20, degree=0)
    monkeypatch.setattr(update_kernels, "_SPLIT_TANH_SHAPES", {})
    monkeypatch.setattr(onednn_tanh, "verified", lambda: bad)
    x, lin = torch.randn(300, 56) * 3, nn.Linear(56, 128)
    y = update_kernels.linear_act(x, lin, "tanh")
    assert list(update_kernels._SPLIT_TANH_SHAPES.values()) == [False]
    with torch.no_grad():
        fused = torch.ops.mkldnn._linear_pointwise(x, lin.weight, lin.bias, "tanh", [], "")
    assert torch.equal(y.detach(), fused)


def test_a_cached_table_that_does_not_fit_or_read_is_read_again(table, tmp_path, monkeypatch):
    monkeypatch.setenv("MARINABENCH_NUMBA_CACHE", str(tmp_path))
    path = onednn_tanh._cache_path()
    coeffs = _mutated(table, interval=20, degree=0).coeffs
    path.write_text(json.dumps({"coeffs_bits": coeffs.view(np.uint32).ravel().tolist(),
                                "linear_below_bits": int(table.linear_below.view(np.uint32)),
                                "one_from_bits": int(table.one_from.view(np.uint32))}))
    found = onednn_tanh.verified.__wrapped__()
    assert found is not None and np.array_equal(_bits(found.coeffs), _bits(table.coeffs))
    assert json.loads(path.read_text())["coeffs_bits"] == table.coeffs.view(np.uint32).ravel().tolist()
    path.write_text('{"coeffs_bits": [1, 2')  # a cache that does not read (cut short, say) is read again too
    assert onednn_tanh._read_cached(path) is None
    found = onednn_tanh.verified.__wrapped__()
    assert found is not None and np.array_equal(_bits(found.coeffs), _bits(table.coeffs))


def test_no_table_in_a_dump_or_a_failed_read_leaves_the_fused_call(tmp_path, monkeypatch):
    (tmp_path / "dnnl_dump_cpu_other.0.bin").write_bytes(b"\0" * 4096)
    with pytest.raises(RuntimeError, match="no tanh coefficient table"):
        onednn_tanh._find_table(tmp_path)

    def fails(refresh=False):
        raise RuntimeError("no tanh coefficient table in oneDNN's JIT dump")

    monkeypatch.setattr(onednn_tanh, "load_table", fails)
    monkeypatch.setattr(onednn_tanh, "_wanted", lambda: True)
    assert onednn_tanh.verified.__wrapped__() is None


def test_the_switch_turns_it_off(monkeypatch):
    monkeypatch.setenv(onednn_tanh.ENV_SWITCH, "0")
    assert not onednn_tanh._wanted()
    assert onednn_tanh.verified.__wrapped__() is None
