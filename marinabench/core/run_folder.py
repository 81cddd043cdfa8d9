"""Training run folders as files: the multi-seed record (``seeds.json``), each seed's folder, and the
policy model a run saves (its zip and observation normaliser). Below every stage, so that loading a
policy or reporting on one reads the folder without training, selection or simulator code."""

from __future__ import annotations

import contextlib
import importlib
import json
import pickle
import sys
import zipfile
from pathlib import Path

from marinabench.core.settings import ConfigError

# ----------------------------------------------------------------------------- several seeds
#: ``kind`` of the file that marks a multi-seed run folder (``OUT/seeds.json``).
SEEDS_KIND = "marinabench.train_seeds"


def seed_dir(out: Path, seed: int) -> Path:
    """The run folder of one training seed inside a multi-seed run folder."""
    return Path(out) / f"seed-{int(seed)}"


def read_seed_run(out: Path) -> dict | None:
    """``OUT/seeds.json`` of a multi-seed run folder, or None when ``out`` is not one."""
    path = Path(out) / "seeds.json"
    if not path.exists():
        return None
    record = json.loads(path.read_text())
    if record.get("kind") != SEEDS_KIND:
        raise ConfigError(path, "kind", f"expected {SEEDS_KIND!r}, got {record.get('kind')!r}")
    return record


# ----------------------------------------------------------------------------- the saved policy
def model_file(path: str | Path) -> Path:
    """The model zip of a policy given as a zip or a run folder (``best_model.zip``)."""
    p = Path(path)
    return p / "best_model.zip" if p.is_dir() else p


def normalizer_file(model_path: Path) -> Path | None:
    """``STEM_vecnormalize.pkl`` beside the model (else ``vecnormalize.pkl``), None if absent."""
    for p in (model_path.with_name(model_path.stem + "_vecnormalize.pkl"), model_path.with_name("vecnormalize.pkl")):
        if p.exists():
            return p
    return None


def _reason(exc: BaseException) -> str:
    """Why a model or normaliser file did not load, in a few words (the underlying error's first line)."""
    cause = exc.__cause__ or exc
    if isinstance(cause, zipfile.BadZipFile):
        return "not a zip file"
    text = str(cause).strip().splitlines()
    return f"{type(cause).__name__}: {text[0]}" if text else type(cause).__name__


LEGACY_PICKLE_MODULES = {
    "marinabench.train": "marinabench.core.schedules",  # LinearSchedule (learning_rate of every model zip)
    "marinabench.set_policy": "marinabench.selection.set_policy",  # SensorSetPolicy (set-policy zips)
}
"""Module paths that model zips saved before the package's stage layout pickled, and where those
classes live now. Policies in ``results/`` and users' own runs name them; loading maps them."""


@contextlib.contextmanager
def legacy_pickle_paths():
    """Let pickle resolve :data:`LEGACY_PICKLE_MODULES` for the duration of a load (and only then)."""
    added = []
    for old, new in LEGACY_PICKLE_MODULES.items():
        if old not in sys.modules:
            sys.modules[old] = importlib.import_module(new)
            added.append(old)
    try:
        yield
    finally:
        for old in added:
            sys.modules.pop(old, None)


def load_ppo(path: str | Path, cls=None, **kwargs):
    """``PPO.load`` (or ``cls.load``, a PPO subclass) on CPU; a missing file, a corrupt zip or a zip that is
    no SB3 model is refused."""
    from stable_baselines3 import PPO  # torch: loaded only where a policy is

    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"policy model not found: {path}")
    kwargs.setdefault("device", "cpu")
    try:
        with legacy_pickle_paths():
            return (cls or PPO).load(path, **kwargs)
    except (ValueError, AssertionError, KeyError, TypeError, AttributeError, EOFError, RuntimeError,
            zipfile.BadZipFile, pickle.UnpicklingError) as exc:
        raise ConfigError(path, "", f"not a Stable-Baselines3 PPO model ({_reason(exc)})") from None


def load_normalizer(path: str | Path):
    """The pickled ``VecNormalize`` saved with a model; a corrupt or foreign pickle is refused."""
    try:
        with open(path, "rb") as fh:
            vn = pickle.load(fh)
    except (pickle.UnpicklingError, EOFError, AttributeError, ImportError, IndexError, KeyError, TypeError,
            ValueError) as exc:
        raise ConfigError(path, "", f"corrupt observation normaliser ({_reason(exc)})") from None
    if not all(hasattr(vn, a) for a in ("obs_rms", "clip_obs", "epsilon", "norm_obs")):
        raise ConfigError(path, "", f"not an observation normaliser (a pickled {type(vn).__name__}, "
                          "expected VecNormalize)")
    return vn


