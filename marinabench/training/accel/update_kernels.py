"""The PPO update's MLP arithmetic on oneDNN (``TrainConfig.update_kernels``).

On this project's x86 machines torch's CPU wheels run ``nn.Linear`` on MKL's ``sgemm`` and
``torch.tanh`` on MKL's vector maths library, and MKL picks its code path by CPU vendor: on the AMD
EPYC (Zen 5) it runs ``mkl_blas_def_sgemm_kernel_0_zen`` (AVX2) and ``mkl_vml_kernel_sTanh_EXHAynn``
(generic, not vectorised; ``perf``). The same torch carries oneDNN, which dispatches on the CPU's
features: its fp32 inner product runs AVX-512. At the paper's minibatch (2500 × 128 × 128, one
thread, docs/benchmarks.md, ``ppo_minibatch_cost``): ``addmm`` 866 µs, oneDNN's linear 378 µs;
``torch.tanh`` of 2500 × 128 775 µs, oneDNN's linear with the tanh fused 464 µs.

:func:`install` turns a policy's MLPs (``nn.Sequential`` of ``nn.Linear`` and ``nn.Tanh``/``nn.ReLU``)
into :class:`KernelMLP`: the same modules, parameters and ``state_dict``; a forward *with autograd on*
(the PPO update) runs each Linear and its activation as one oneDNN call (:func:`linear_act`), and its
backward's dL/dx on oneDNN (dL/dW on MKL, which takes the transposed operand in place). Forwards without autograd (acting while collecting, validating, ``compare``)
stay on torch's own kernels, so every action is computed as before. The update's sums are ordered
differently from MKL's (round-off differs, like ``torch_threads``), so this changes a run's bits:
``update_kernels`` is part of a run's identity, not a speed field.

Where oneDNN's tanh gathers its coefficients (AVX2, no AVX-512: the Zen 3 VMs), a Linear + tanh runs as
oneDNN's Linear followed by :func:`marinabench.training.accel.onednn_tanh.tanh_`, which computes oneDNN's tanh bit for bit
without the gathers, once a per-shape check has shown the fused call's bits (:data:`_SPLIT_TANH_SHAPES`).
"""

from __future__ import annotations

import functools

import numpy as np
import torch
from numba import njit
from torch import nn

from marinabench.training.accel import onednn_tanh

_ACTIVATIONS = {nn.Tanh: "tanh", nn.ReLU: "relu"}

# tanh(x) ≈ x·P(x²)/Q(x²) with x clamped to ±7.905, x itself for |x| < 4e-4 and ±1 for |x| ≥ 9: the float32
# rational approximation of Eigen's ``ptanh`` (also XLA's). Against float64 tanh on a 2·10⁶-point grid
# over [-12, 12]: at most 4.5 ULP, 2.7e-7 absolute (torch.tanh: 0.51 ULP); tested.
_TANH_CLAMP = np.float32(7.90531110763549805)
_TANH_LINEAR_BELOW = np.float32(0.0004)
_TANH_ONE_FROM = np.float32(9.0)  # float32 tanh(x) rounds to ±1 from |x| ≈ 9.01; the rational gives 1 - 4 ULP
_TANH_P = tuple(np.float32(c) for c in (4.89352455891786e-03, 6.37261928875436e-04, 1.48572235717979e-05,
                                         5.12229709037114e-08, -8.60467152213735e-11, 2.00018790482477e-13,
                                         -2.76076847742355e-16))
_TANH_Q = tuple(np.float32(c) for c in (4.89352518554385e-03, 2.26843463243900e-03, 1.18534705686654e-04,
                                         1.19825839466702e-06))


@njit(cache=True, fastmath={"contract"}, error_model="numpy")
def _fast_tanh_kernel(flat):
    p1, p3, p5, p7, p9, p11, p13 = _TANH_P
    q0, q2, q4, q6 = _TANH_Q
    for i in range(flat.size):
        x = flat[i]
        v = min(max(x, -_TANH_CLAMP), _TANH_CLAMP)
        v2 = v * v
        p = v2 * (v2 * (v2 * (v2 * (v2 * (v2 * p13 + p11) + p9) + p7) + p5) + p3) + p1
        q = v2 * (v2 * (v2 * q6 + q4) + q2) + q0
        r = x if abs(x) < _TANH_LINEAR_BELOW else v * p / q
        flat[i] = (1.0 if x > 0 else -1.0) if abs(x) >= _TANH_ONE_FROM else r


def fast_tanh_(x: torch.Tensor) -> torch.Tensor:
    """tanh of a contiguous float32 CPU tensor, in place (no autograd): single-threaded and vectorised,
    ~8x faster than ``torch.tanh`` where MKL runs its scalar tanh (AMD CPUs); NaN stays NaN."""
    if not (x.dtype == torch.float32 and x.device.type == "cpu" and x.is_contiguous()):
        raise ValueError("fast_tanh_ takes a contiguous float32 CPU tensor")
    _fast_tanh_kernel(x.detach().view(-1).numpy())
    return x


@functools.cache
def onednn_available() -> bool:
    """Whether this torch has oneDNN's fused linear (``torch.ops.mkldnn._linear_pointwise``) and it
    agrees with ``F.linear`` + ``tanh`` on a small case (to 1e-5)."""
    try:
        op = torch.ops.mkldnn._linear_pointwise
        if not torch.backends.mkldnn.is_available():
            return False
        gen = torch.Generator().manual_seed(0)
        x, w, b = (torch.randn(*s, generator=gen) for s in ((7, 5), (3, 5), (3,)))
        return bool(torch.allclose(op(x, w, b, "tanh", [], ""), torch.tanh(nn.functional.linear(x, w, b)),
                                   atol=1e-5))
    except (AttributeError, RuntimeError):
        return False


def _linear(x: torch.Tensor, w: torch.Tensor, b: torch.Tensor | None, act: str = "none") -> torch.Tensor:
    """``act(x Wᵀ + b)`` on oneDNN; a tanh as oneDNN's Linear + :func:`onednn_tanh.tanh_` where that gives the fused
    call's bits (:data:`_SPLIT_TANH_SHAPES`)."""
    op = torch.ops.mkldnn._linear_pointwise
    table = onednn_tanh.verified() if act == "tanh" else None
    if table is None:
        return op(x, w, b, act, [], "")
    key = (tuple(x.shape), x.stride(), tuple(w.shape), b is None, torch.get_num_threads())
    split_ok = _SPLIT_TANH_SHAPES.get(key)
    if split_ok is None:  # the first call of this shape runs both ways and keeps the verdict
        fused = op(x, w, b, "tanh", [], "")
        split = onednn_tanh.tanh_(op(x, w, b, "none", [], ""), table)
        _SPLIT_TANH_SHAPES[key] = bool(torch.equal(fused.view(torch.int32), split.view(torch.int32)))
        return fused
    return onednn_tanh.tanh_(op(x, w, b, "none", [], ""), table) if split_ok else op(x, w, b, "tanh", [], "")


_SPLIT_TANH_SHAPES: dict[tuple, bool] = {}
"""Per (x shape and strides, weight shape, no bias, torch threads): whether oneDNN's Linear alone followed by
:func:`onednn_tanh.tanh_` gives the bits of oneDNN's Linear with the tanh fused (both must sum in the same order:
they are different oneDNN primitives, so a oneDNN that picks another kernel with the tanh fused is caught). Where
oneDNN's tanh gathers its coefficients (:mod:`~marinabench.training.accel.onednn_tanh`), the split call is the faster."""


class _LinearAct(torch.autograd.Function):
    """y = act(x Wᵀ + b) and its gradients: the forward and dL/dx on oneDNN, dL/dW on MKL (:func:`_weight_grads`)."""

    @staticmethod
    def forward(ctx, x, w, b, act: str):
        if act == "fast_tanh":
            y = fast_tanh_(_linear(x, w, b))
            act = "tanh"  # its backward: dtanh = 1 - y², from the output as computed
        else:
            y = _linear(x, w, b, act)
        ctx.act = act
        ctx.save_for_backward(x, w, y)
        return y

    @staticmethod
    @torch.autograd.function.once_differentiable  # the oneDNN op has no autograd: a second derivative is refused
    def backward(ctx, grad_y):
        x, w, y = ctx.saved_tensors
        if ctx.act == "tanh":
            grad_y = torch.ops.aten.tanh_backward(grad_y, y)
        elif ctx.act == "relu":
            grad_y = torch.ops.aten.threshold_backward(grad_y, y, 0)
        grad_y = grad_y.contiguous()
        grad_x = _linear(grad_y, w.t().contiguous(), None) if ctx.needs_input_grad[0] else None
        grad_w = grad_b = None
        if ctx.needs_input_grad[1] or ctx.needs_input_grad[2]:
            grad_w, grad_b = _weight_grads(grad_y, x, w, ctx.needs_input_grad[2])
        return grad_x, grad_w if ctx.needs_input_grad[1] else None, grad_b, None


def _weight_grads(grad_y, x, w, with_bias: bool):
    """(dL/dW, dL/db or None). dL/dW = grad_yᵀ x is a reduction over the batch: MKL's sgemm takes the
    transposed view as it is, where oneDNN's inner product wants both operands transposed into new
    memory. Within a whole minibatch step (paper sizes, two threads) this was the fastest of three:
    8.3-9.7 ms per step against 10.7-12.8 ms (oneDNN on transposed views) and 12.6-13.5 ms (oneDNN's
    backward-weights primitive, whose two conversions to its layout allocate 1.3 MB each)."""
    return grad_y.t() @ x, grad_y.sum(0) if with_bias else None


def tanh_path() -> str:
    """How ``update_kernels: onednn`` runs a Linear + tanh on this host (for benchmark headers)."""
    if onednn_tanh.verified() is not None:
        return "oneDNN's Linear, then its tanh without gathers (onednn_tanh: the same bits as the fused call)"
    return "oneDNN's fused Linear + tanh"


def linear_act(x: torch.Tensor, linear: nn.Linear, act: str = "none") -> torch.Tensor:
    """``act(linear(x))`` on oneDNN, differentiable (act: 'none', 'tanh', 'relu', or 'fast_tanh': the
    Linear on oneDNN, then :func:`fast_tanh_`)."""
    return _LinearAct.apply(x, linear.weight, linear.bias, act)


class KernelMLP(nn.Sequential):
    """An ``nn.Sequential`` of Linear and Tanh/ReLU layers whose forward with autograd on runs on oneDNN
    (:func:`linear_act`, a Linear and the activation after it in one call; inputs of more than two dimensions,
    such as a set policy's (batch, sensors, features), as their rows); without autograd, or for inputs
    oneDNN does not take here (not float32 on the CPU), the plain ``nn.Sequential`` forward."""

    fast_tanh_act = "tanh"
    """The activation name a Tanh layer runs as: oneDNN's fused tanh here, :func:`fast_tanh_` in
    :class:`FastTanhKernelMLP`."""

    def forward(self, x):
        if not (torch.is_grad_enabled() and x.dim() >= 1 and x.dtype == torch.float32 and x.device.type == "cpu"):
            return super().forward(x)
        if x.dim() != 2:
            lead = x.shape[:-1]
            y = self.forward(x.reshape(-1, x.shape[-1]))
            return y.reshape(*lead, y.shape[-1])
        for linear, act_type in mlp_layers(self):
            act = _ACTIVATIONS.get(act_type, "none")
            x = linear_act(x, linear, self.fast_tanh_act if act == "tanh" else act)
        return x


class FastTanhKernelMLP(KernelMLP):
    """:class:`KernelMLP` whose tanh layers run :func:`fast_tanh_` after oneDNN's Linear
    (``update_kernels: onednn-fast-tanh``): on AVX2 CPUs oneDNN's fused tanh costs more than its Linear
    (1.26 ms against 1.0 ms at 2500 × 128 × 128 on the Zen 3 VM), the fast tanh 0.13 ms."""

    fast_tanh_act = "fast_tanh"


def mlp_layers(module: nn.Module) -> list[tuple[nn.Linear, type | None]] | None:
    """``[(linear, activation class or None), ...]`` of an ``nn.Sequential`` (or subclass) of Linear layers,
    each followed by at most one Tanh/ReLU; None for any other module (``[]`` for an empty Sequential).
    The one reading of a policy MLP's shape: these kernels and :mod:`~marinabench.training.accel.lean_forward` use it."""
    if not isinstance(module, nn.Sequential):
        return None
    layers: list[tuple[nn.Linear, type | None]] = []
    for m in module:
        if type(m) is nn.Linear:
            layers.append((m, None))
        elif type(m) in _ACTIVATIONS and layers and layers[-1][1] is None:
            layers[-1] = (layers[-1][0], type(m))
        else:
            return None
    return layers


def _eligible(module: nn.Module) -> bool:
    """An ``nn.Sequential`` (exactly) that starts with a Linear and holds only Linears, each followed by at
    most one Tanh/ReLU."""
    return type(module) is nn.Sequential and bool(mlp_layers(module))


def install(policy: nn.Module, kernels: str = "onednn") -> int:
    """Turn every eligible MLP in ``policy`` into a :class:`KernelMLP` ('onednn') or
    :class:`FastTanhKernelMLP` ('onednn-fast-tanh') in place (same modules and parameters, so an optimiser
    built on them is unaffected); the number turned. Raises RuntimeError if this torch has no usable
    oneDNN (:func:`onednn_available`)."""
    classes = {"onednn": KernelMLP, "onednn-fast-tanh": FastTanhKernelMLP}
    if kernels not in classes:
        raise ValueError(f"kernels must be one of {sorted(classes)}, got {kernels!r}")
    if not onednn_available():
        raise RuntimeError(f"update_kernels {kernels!r} needs a torch built with oneDNN "
                           "(torch.ops.mkldnn._linear_pointwise); use 'aten'")
    turned = 0
    for module in policy.modules():
        if _eligible(module):
            module.__class__ = classes[kernels]
            turned += 1
    return turned


__all__ = ["FastTanhKernelMLP", "KernelMLP", "fast_tanh_", "install", "linear_act", "mlp_layers", "onednn_available",
           "tanh_path"]
