"""Input checks of the particle filter's Python functions: the tracker keys, time steps, masks,
measurements and camera inputs are validated and brought to the contiguous dtypes the numba
kernels take (a ValueError names what is wrong). Shared with the EKF (:mod:`marinabench.trackers.gaussian`).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from marinabench.sensing.sensors import IMAGE_PARAMS_SIZE, IMG_FLAG
from marinabench.trackers.pf.belief import ParticleBelief
from marinabench.trackers.pf.config import JIT, POS_DIM, STATE_DIM, TrackerConfig

__all__ = [
    "CameraInputs",
    "as_keys",
    "as_mask",
    "as_measurements",
    "as_steps",
    "check_belief",
    "ensure_slot_counters",
    "first_invalid_measurement",
    "image_inputs",
]


class CameraInputs(NamedTuple):
    """The image-space inputs of a sensing update (:func:`marinabench.trackers.pf.update_step`)."""

    pix: np.ndarray | None
    """(E, S, 2) measured pixels (u_m, v_m) of the camera slots (anything elsewhere)."""
    sensor_params: np.ndarray | None
    """(S, 22) the sensors' likelihood table (:func:`marinabench.sensing.sensors.likelihood_table`;
    slot s = sensor s), or (E, S, 22) one per row."""


def as_keys(keys, n_episodes: int) -> np.ndarray:
    """(E,) contiguous uint64 tracker keys (non-negative integers of any integer dtype)."""
    keys = np.asarray(keys)
    if keys.shape != (n_episodes,):
        raise ValueError(f"keys must have shape ({n_episodes},), got {keys.shape}")
    if keys.dtype != np.uint64:
        if not np.issubdtype(keys.dtype, np.integer) or (keys < 0).any():
            raise ValueError("keys must be non-negative integers (np.uint64)")
        keys = keys.astype(np.uint64)
    return np.ascontiguousarray(keys)


def as_steps(t, n_episodes: int) -> np.ndarray:
    """(E,) int64 time-step indices from a scalar or an (E,) array, all >= 0."""
    if np.ndim(t) == 0:
        t_int = int(t)
        if t_int < 0:
            raise ValueError("time-step indices t must be non-negative")
        return np.full(n_episodes, t_int, dtype=np.int64)
    t = np.ascontiguousarray(t, dtype=np.int64)
    if t.shape != (n_episodes,):
        raise ValueError(f"t must be a scalar or have shape ({n_episodes},), got {t.shape}")
    if n_episodes and t.min() < 0:
        raise ValueError("time-step indices t must be non-negative")
    return t


def as_mask(mask, n_episodes: int, name: str) -> np.ndarray:
    """(E,) contiguous bool (all False for None); ``name`` is the argument's, for the error."""
    if mask is None:
        return np.zeros(n_episodes, dtype=bool)
    mask = np.ascontiguousarray(mask, dtype=bool)
    if mask.shape != (n_episodes,):
        raise ValueError(f"{name} must have shape ({n_episodes},), got {mask.shape}")
    return mask


@njit(**JIT)
def first_invalid_measurement(z, R, has_z):
    """Index e * S + s of the first valid slot whose z (E, S, 2) is not finite or R (E, S, 2, 2)
    not positive definite (symmetrised); -1 if none."""
    for e in range(z.shape[0]):
        for s in range(z.shape[1]):
            if not has_z[e, s]:
                continue
            r00 = R[e, s, 0, 0]
            r11 = R[e, s, 1, 1]
            r01 = 0.5 * (R[e, s, 0, 1] + R[e, s, 1, 0])
            finite = np.isfinite(z[e, s, 0]) and np.isfinite(z[e, s, 1]) and np.isfinite(r01)
            if not (finite and r00 > 0.0 and r00 * r11 - r01 * r01 > 0.0 and np.isfinite(r11)):
                return e * z.shape[1] + s
    return -1


def as_measurements(z, R, has_z, n_episodes: int):
    """Normalise to z (E, S, 2), R (E, S, 2, 2), has_z (E, S) (from (E, 2), (E, 2, 2), (E,) for
    one slot); validate the valid slots."""
    z = np.ascontiguousarray(z, dtype=np.float64)
    R = np.ascontiguousarray(R, dtype=np.float64)
    has_z = np.ascontiguousarray(has_z, dtype=bool)
    if z.ndim == 2:
        z, R, has_z = z[:, None], R[:, None], has_z[:, None]
    E = n_episodes
    if z.ndim != 3 or z.shape[0] != E or z.shape[2] != POS_DIM:
        raise ValueError(f"z must have shape ({E}, 2) or ({E}, S, 2), got {z.shape}")
    S = z.shape[1]
    if R.shape != (E, S, POS_DIM, POS_DIM) or has_z.shape != (E, S):
        raise ValueError(f"R must be ({E}, {S}, 2, 2) and has_z ({E}, {S}) to match z")
    bad = first_invalid_measurement(z, R, has_z)
    if bad >= 0:
        e, s = divmod(bad, S)
        raise ValueError(
            f"episode {e}, slot {s}: z must be finite and R finite, symmetric positive definite"
        )
    return z, R, has_z


def image_inputs(pix, sensor_params, has_z, config: TrackerConfig):
    """pix (E, S, 2) and the likelihood table (1 or E, S, 22) for the kernels, from pix (E, S, 2)
    or (E, 2) and a per-slot table (S, 22) shared by every row, or one per row (E, S, 22). Without
    a table, or unless ``config.camera_likelihood == "image"``, zeros: every slot is Cartesian."""
    E, S = has_z.shape
    if sensor_params is None or config.camera_likelihood != "image":
        return np.zeros((E, S, POS_DIM)), np.zeros((1, S, IMAGE_PARAMS_SIZE))
    cam = np.ascontiguousarray(sensor_params, dtype=np.float64)
    if cam.shape == (S, IMAGE_PARAMS_SIZE):
        cam = cam[None]
    if cam.shape not in ((1, S, IMAGE_PARAMS_SIZE), (E, S, IMAGE_PARAMS_SIZE)):
        raise ValueError(f"sensor_params must have shape ({S}, {IMAGE_PARAMS_SIZE}) or ({E}, {S}, "
                         f"{IMAGE_PARAMS_SIZE}), got {cam.shape}")
    if pix is None:
        raise ValueError("pix is required with sensor_params under camera_likelihood='image'")
    pix = np.ascontiguousarray(pix, dtype=np.float64)
    if pix.ndim == 2:
        pix = pix[:, None]
    if pix.shape != (E, S, POS_DIM):
        raise ValueError(f"pix must have shape ({E}, {S}, 2), got {pix.shape}")
    use = has_z & (cam[:, :, IMG_FLAG] > 0.0)
    if not np.isfinite(pix[use]).all():
        raise ValueError("pix must be finite in the camera slots that hold a detection")
    return pix, cam


def ensure_slot_counters(belief: ParticleBelief, n_slots: int) -> None:
    """Grow ``belief.consecutive_gated`` to at least ``n_slots`` columns (new columns start at 0)."""
    have = belief.consecutive_gated.shape[1]
    if n_slots > have:
        belief.consecutive_gated = np.ascontiguousarray(
            np.pad(belief.consecutive_gated, ((0, 0), (0, n_slots - have)))
        )


def check_belief(belief: ParticleBelief, config: TrackerConfig) -> None:
    """ValueError unless ``belief`` has P = config.n_particles particles of 4 states and a bootstrap
    buffer of K = config.bootstrap_detections."""
    if belief.particles.shape[1:] != (config.n_particles, STATE_DIM):
        raise ValueError(
            f"belief has particles {belief.particles.shape}, config expects P={config.n_particles}"
        )
    if belief.boot_z.shape[1] != config.bootstrap_detections:
        raise ValueError("belief bootstrap buffer does not match config.bootstrap_detections")
