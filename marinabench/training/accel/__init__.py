"""Speed-ups of PPO training, reached through one entry: :func:`configure`.

A run states the speed-ups it chose as :class:`AccelOptions` (``marinabench.training.ppo.accel_options`` reads
them off a ``TrainConfig``); :func:`configure` checks that they run here and returns an :class:`Accel`, which
the run asks at each point for what it needs: the PPO class (SB3's or the pipelined one), the model's update
kernels and acting forward, torch's threads per phase, numba's threading layer, a validation process, the
threads a run keeps busy. Nothing else reaches this package's modules.

Importing this package, or any module in it, patches nothing. With every option off (``AccelOptions()``)
a run is SB3's own PPO: its ``PPO`` class, its policy's own modules and forward, torch.distributions'
argument checks on, torch's and numba's threads as they were (tested).
"""

from __future__ import annotations

import contextlib
from dataclasses import dataclass

from marinabench.core.settings import ConfigError
from marinabench.training.accel import numba_threads

KERNELS = ("aten", "onednn", "onednn-fast-tanh")
"""``AccelOptions.update_kernels``: 'aten' (torch's own kernels: off) or one of
:func:`marinabench.training.accel.update_kernels.install`'s."""


@dataclass(frozen=True)
class AccelOptions:
    """The speed-ups of one run; the defaults are all off (SB3's own PPO)."""

    update_kernels: str = "aten"
    """The PPO update's MLP arithmetic: 'aten' (torch's), 'onednn' or 'onednn-fast-tanh'
    (:mod:`~marinabench.training.accel.update_kernels`)."""
    pipeline: bool = False
    """Each update in a process of its own beside the next collection
    (:class:`~marinabench.training.accel.ppo_pipeline.PipelinedPPO`)."""
    lean_forward: bool = False
    """torch.distributions' argument checks off while learning, and the lean acting forward
    (:mod:`~marinabench.training.accel.lean_forward`); bit-identical."""
    tracker_parallel: bool = False
    """Start numba's threading layer (TBB where installed) before the tracker's parallel kernels run
    (:mod:`~marinabench.training.accel.numba_threads`)."""
    validation_process: bool = False
    """Validate in a process of its own beside training (:mod:`~marinabench.training.accel.validation_process`)."""
    collect_threads: int | None = None
    """torch intra-op threads while collecting and validating; None: torch's setting stays."""
    update_threads: int | None = None
    """torch intra-op threads in the PPO update (and from the run's start); None: torch's setting stays."""
    simulation_workers: int = 0
    """Processes the simulation runs in (0: this one): counted by :meth:`Accel.busy_threads`."""


def configure(options: AccelOptions, source: str = "training config") -> Accel:
    """The one way into this package: ``options`` checked to run on this torch (a ConfigError naming
    ``source`` if its oneDNN cannot take ``update_kernels``), as an :class:`Accel`. Changes nothing."""
    if options.update_kernels not in KERNELS:
        raise ValueError(f"update_kernels must be one of {KERNELS}, got {options.update_kernels!r}")
    if options.update_kernels != "aten":
        from marinabench.training.accel import update_kernels  # torch at import: heavy

        if not update_kernels.onednn_available():
            raise ConfigError(source, "update_kernels", f"{options.update_kernels!r}: this torch has no usable "
                              "oneDNN (torch.ops.mkldnn._linear_pointwise); use 'aten' (--update-kernels aten)")
    return Accel(options)


class Accel:
    """A run's configured speed-ups (:func:`configure`): each method applies one at its point of the run."""

    def __init__(self, options: AccelOptions) -> None:
        self.options = options

    def ppo_class(self) -> type:
        """SB3's ``PPO``, or :class:`~marinabench.training.accel.ppo_pipeline.PipelinedPPO` with ``pipeline``."""
        if self.options.pipeline:
            from marinabench.training.accel.ppo_pipeline import PipelinedPPO  # SB3 at import: heavy

            return PipelinedPPO
        from stable_baselines3 import PPO  # torch: heavy

        return PPO

    def start(self) -> str | None:
        """At the run's start, before any parallel kernel: torch's update threads, and numba's threading layer
        started (``tracker_parallel``). Returns that layer's name, or None when it was not asked for."""
        if self.options.update_threads is not None:
            import torch  # heavy

            torch.set_num_threads(self.options.update_threads)
        return numba_threads.prefer_tbb() if self.options.tracker_parallel else None

    def install(self, model):
        """``model`` (built or loaded) with its acting policies (the live one and a pipelined run's frozen copy)
        on the lean forward and its policy's MLPs on the update kernels, as the options ask; returned."""
        if self.options.lean_forward:
            from marinabench.training.accel import lean_forward  # torch at import: heavy

            for policy in (model.policy, getattr(model, "behaviour_policy", None)):
                if policy is not None:
                    lean_forward.install(policy)
        if self.options.update_kernels != "aten":
            from marinabench.training.accel import update_kernels  # torch at import: heavy

            configure(self.options)
            update_kernels.install(model.policy, self.options.update_kernels)
        return model

    def callbacks(self) -> list:
        """SB3 callbacks to append last to a run's own: torch's threads per phase (none when pipelined: one
        thread throughout, set by :meth:`start`)."""
        o = self.options
        if o.pipeline or o.collect_threads is None or o.update_threads is None:
            return []
        from marinabench.training.accel.phase_threads import TorchThreads  # SB3 at import: heavy

        return [TorchThreads(o.collect_threads, o.update_threads)]

    def collect_phase(self) -> None:
        """torch's threads set for collecting and validating (a run's last validation, after ``learn``)."""
        if self.options.collect_threads is not None:
            import torch  # heavy

            torch.set_num_threads(self.options.collect_threads)

    def acting(self) -> contextlib.AbstractContextManager:
        """The context ``learn`` runs in: torch.distributions' argument checks off with ``lean_forward``."""
        if not self.options.lean_forward:
            return contextlib.nullcontext()
        from marinabench.training.accel import lean_forward  # torch at import: heavy

        return lean_forward.unchecked_distributions()

    def validator(self, layout: str, routes: str, cfg, policy):
        """A :class:`~marinabench.training.accel.validation_process.ValidationProcess` for the run's validations
        with ``validation_process`` (closed by the caller), else None (validate in this process)."""
        if not self.options.validation_process:
            return None
        from marinabench.training.accel.validation_process import ValidationProcess  # heavy: torch

        return ValidationProcess(layout, routes, cfg, policy)

    def busy_threads(self) -> int:
        """Threads one training process keeps busy at once: the PPO update's and collection's torch threads, or
        the simulation workers while they step; pipelined, the update process beside the collection (in this
        process, or in its simulation workers); the tracker's parallel kernels in this process."""
        o, workers = self.options, self.options.simulation_workers
        parallel_tracker = numba_threads.parallel_threads() if o.tracker_parallel and not workers else 1
        if o.pipeline:  # the update process, beside collection; the kernels get all threads between updates
            return max(1 + max(1, workers), parallel_tracker)
        return max(o.update_threads or 1, o.collect_threads or 1, workers, parallel_tracker)


__all__ = ["KERNELS", "Accel", "AccelOptions", "configure"]
