"""The SB3 callbacks of a training run: the entropy schedule, the progress bar, and the periodic validation with
its checkpoints; the run's speed-ups add theirs last (:meth:`marinabench.training.accel.Accel.callbacks`)."""

from __future__ import annotations

from pathlib import Path

from stable_baselines3.common.callbacks import BaseCallback
from tqdm.auto import tqdm

from marinabench.training import checkpoints
from marinabench.training.accel import Accel
from marinabench.training.config import TrainConfig


class EntropySchedule(BaseCallback):
    """Sets ``ent_coef`` from the linear schedule at each rollout start.

    Progress is taken from the step counter and the configured budget (not SB3's cached progress, which is
    stale right after a resume).
    """

    def __init__(self, cfg: TrainConfig, state: dict) -> None:
        super().__init__()
        self.cfg, self.state = cfg, state

    def _on_rollout_start(self) -> None:
        self.state["rollout_start_timesteps"] = self.model.num_timesteps  # where a Ctrl-C rolls back to
        progress_remaining = 1.0 - self.model.num_timesteps / self.cfg.total_timesteps
        self.model.ent_coef = self.cfg.ent_coef(max(progress_remaining, 0.0))
        self.logger.record("train/ent_coef", self.model.ent_coef)

    def _on_step(self) -> bool:
        return True


class Progress(BaseCallback):
    """tqdm bar over environment steps, with steps/s and the best validation RMSE so far."""

    def __init__(self, cfg: TrainConfig, state: dict) -> None:
        super().__init__()
        self.cfg, self.state = cfg, state

    def _on_training_start(self) -> None:
        self.bar = tqdm(total=self.cfg.total_timesteps, initial=self.model.num_timesteps, unit="step",
                        desc="train", smoothing=0.05, disable=self.state.get("quiet", False))
        self.last = self.model.num_timesteps

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        self.bar.update(self.model.num_timesteps - self.last)
        self.last = self.model.num_timesteps
        best = self.state.get("best_rmse_m")
        self.bar.set_postfix_str(f"best eval RMSE {best:.2f} m" if best is not None else "")

    def _on_training_end(self) -> None:
        self.bar.close()


class Validate(BaseCallback):
    """Every ``eval_every_steps``: validation rollouts, best-model and last-model checkpoints (with a
    ``validator``, :class:`~marinabench.training.accel.validation_process.ValidationProcess`, the rollouts run in
    its process and each result is recorded at the first rollout end after it is in)."""

    def __init__(self, cfg: TrainConfig, run: Path, evaluator, state: dict, validator=None) -> None:
        super().__init__()
        self.cfg, self.run, self.evaluator, self.state, self.validator = cfg, run, evaluator, state, validator

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        state = self.state
        if self.validator is not None:
            checkpoints.record_validations(self.validator.ready(), self.run, state, self.logger)
        if self.model.num_timesteps >= state["next_eval"]:
            if self.validator is None:
                checkpoints.evaluate_and_checkpoint(self.model, self.run, self.evaluator, state, self.logger)
            else:
                checkpoints.submit_validation(self.model, self.run, self.validator)
            while state["next_eval"] <= self.model.num_timesteps:
                state["next_eval"] += self.cfg.eval_every_steps


class ResumePoints(BaseCallback):
    """At every rollout start (after the previous update, before any step of this rollout): the resume point
    (:func:`~marinabench.training.checkpoints.save_resume_point`), which ``--resume`` continues from
    bit-identically."""

    def __init__(self, run: Path, state: dict, venv) -> None:
        super().__init__()
        self.run, self.state, self.venv = run, state, venv

    def _on_rollout_start(self) -> None:
        checkpoints.save_resume_point(self.model, self.venv, self.run, self.state)

    def _on_step(self) -> bool:
        return True


def make_callbacks(cfg: TrainConfig, run: Path, evaluator, state: dict, speed: Accel, validator=None,
                   resume_points=None) -> list:
    """A run's callbacks in their order: entropy schedule, resume points (``resume_points``: the VecMonitor of a
    leg that takes them, else None), progress, validation, then the speed-ups' (torch's threads per phase last,
    so a validation at a rollout's end runs with the collection's threads)."""
    points = [] if resume_points is None else [ResumePoints(run, state, resume_points)]
    return [EntropySchedule(cfg, state), *points, Progress(cfg, state), Validate(cfg, run, evaluator, state, validator),
            *speed.callbacks()]


__all__ = ["EntropySchedule", "Progress", "ResumePoints", "Validate", "make_callbacks"]
