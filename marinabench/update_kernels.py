"""The PPO update's MLP arithmetic on oneDNN (issue 14; ``TrainConfig.update_kernels``).

On this project's x86 machines torch's CPU wheels run ``nn.Linear`` on MKL's ``sgemm`` and
``torch.tanh`` on MKL's vector maths library, and MKL picks its code path by CPU vendor: on the AMD
EPYC (Zen 5) it runs ``mkl_blas_def_sgemm_kernel_0_zen`` (AVX2) and ``mkl_vml_kernel_sTanh_EXHAynn``
(generic, not vectorised; ``perf``). The same torch carries oneDNN, which dispatches on the CPU's
features: its fp32 inner product runs AVX-512. At the paper's minibatch (2500 × 128 × 128, one
thread, ``python scripts/ppo_minibatch_cost.py``): ``addmm`` 866 µs, oneDNN's linear 378 µs;
``torch.tanh`` of 2500 × 128 775 µs, oneDNN's linear with the tanh fused 464 µs.

:func:`install` turns a policy's MLPs (``nn.Sequential`` of ``nn.Linear`` and ``nn.Tanh``/``nn.ReLU``)
into :class:`KernelMLP`: the same modules, parameters and ``state_dict``; a forward *with autograd on*
(the PPO update) runs each Linear and its activation as one oneDNN call (:func:`linear_act`), and its
backward's dL/dx on oneDNN (dL/dW on MKL, which takes the transposed operand in place). Forwards without autograd (acting while collecting, validating, ``compare``)
stay on torch's own kernels, so every action is computed as before. The update's sums are ordered
differently from MKL's (round-off differs, like ``torch_threads``), so this changes a run's bits:
``update_kernels`` is part of a run's identity, not a speed field.
"""

from __future__ import annotations

import functools

import torch
from torch import nn

_ACTIVATIONS = {nn.Tanh: "tanh", nn.ReLU: "relu"}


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
    return torch.ops.mkldnn._linear_pointwise(x, w, b, act, [], "")


class _LinearAct(torch.autograd.Function):
    """y = act(x Wᵀ + b) and its gradients: the forward and dL/dx on oneDNN, dL/dW on MKL (:func:`_weight_grads`)."""

    @staticmethod
    def forward(ctx, x, w, b, act: str):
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


def linear_act(x: torch.Tensor, linear: nn.Linear, act: str = "none") -> torch.Tensor:
    """``act(linear(x))`` on oneDNN, differentiable (act: 'none', 'tanh' or 'relu')."""
    return _LinearAct.apply(x, linear.weight, linear.bias, act)


class KernelMLP(nn.Sequential):
    """An ``nn.Sequential`` of Linear and Tanh/ReLU layers whose forward with autograd on runs on oneDNN
    (:func:`linear_act`, a Linear and the activation after it in one call; inputs of more than two dimensions,
    such as a set policy's (batch, sensors, features), as their rows); without autograd, or for inputs
    oneDNN does not take here (not float32 on the CPU), the plain ``nn.Sequential`` forward."""

    def forward(self, x):
        if not (torch.is_grad_enabled() and x.dim() >= 1 and x.dtype == torch.float32 and x.device.type == "cpu"):
            return super().forward(x)
        if x.dim() != 2:
            lead = x.shape[:-1]
            y = self.forward(x.reshape(-1, x.shape[-1]))
            return y.reshape(*lead, y.shape[-1])
        layers = list(self)
        i = 0
        while i < len(layers):
            layer = layers[i]
            nxt = layers[i + 1] if i + 1 < len(layers) else None
            act = _ACTIVATIONS.get(type(nxt), "none")
            x = linear_act(x, layer, act)
            i += 2 if act != "none" else 1
        return x


def _eligible(module: nn.Module) -> bool:
    """An ``nn.Sequential`` (exactly) that starts with a Linear and holds only Linears, each followed by at
    most one Tanh/ReLU."""
    layers = list(module.children())
    return (type(module) is nn.Sequential and bool(layers) and type(layers[0]) is nn.Linear
            and all(type(m) is nn.Linear or type(m) in _ACTIVATIONS for m in layers)
            and not any(type(a) in _ACTIVATIONS and type(b) in _ACTIVATIONS for a, b in zip(layers, layers[1:])))


def install(policy: nn.Module) -> int:
    """Turn every eligible MLP in ``policy`` into a :class:`KernelMLP` in place (same modules and
    parameters, so an optimiser built on them is unaffected); the number turned. Raises RuntimeError
    if this torch has no usable oneDNN (:func:`onednn_available`)."""
    if not onednn_available():
        raise RuntimeError("update_kernels 'onednn' needs a torch built with oneDNN "
                           "(torch.ops.mkldnn._linear_pointwise); use 'aten'")
    turned = 0
    for module in policy.modules():
        if _eligible(module):
            module.__class__ = KernelMLP
            turned += 1
    return turned


__all__ = ["KernelMLP", "install", "linear_act", "onednn_available"]
