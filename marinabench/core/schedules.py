"""Training schedules that a saved policy file carries (SB3 pickles ``learning_rate`` with the model).

It lives below every stage so that loading a policy for evaluation needs no training code.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class LinearSchedule:
    """A value moving linearly from ``initial`` (start of training) to ``final`` (end)."""

    initial: float
    """Value at the first step."""
    final: float
    """Value at the last step."""

    def __call__(self, progress_remaining: float) -> float:
        """SB3 convention: ``progress_remaining`` goes 1 → 0 over training."""
        return self.final + (self.initial - self.final) * float(progress_remaining)


__all__ = ["LinearSchedule"]
