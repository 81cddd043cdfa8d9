"""Training run folders as files: the multi-seed record (``seeds.json``) and each seed's folder. Below every stage, so that loading a policy or reporting on one reads the folder without training code."""

from __future__ import annotations

import json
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
