"""The per-step log: one row per episode step, the single source of truth for its columns.

Written by rollouts (``marinabench compare``) as a hive-partitioned parquet dataset
(``layout=…/selector=…/part-*.parquet``), read by metrics and statistics. Every step of an
episode is a row, bootstrap steps included (``decision`` is False there: the simulator, not the
selector, chose all sensors on). ``check_steps`` validates a table read back.
"""

from __future__ import annotations

import pyarrow as pa

D_LOST_M: float = 50.0
"""Lost-track distance d_lost, metres: a step whose position error exceeds it is lost (SPEC §9).
It defines the logged ``lost`` column; the simulation's default (``SimConfig.d_lost_m``) and the
metrics' default (:func:`marinabench.analysis.metrics.lost_mask`) are this value."""

#: Sentinel for "not applicable" in float columns (e.g. the estimate before initialisation): NaN.
STEP_SCHEMA = pa.schema(
    [
        pa.field("layout", pa.string(), metadata={"doc": "layout name"}),
        pa.field("selector", pa.string(), metadata={"doc": "selector name, e.g. 'eig', 'policy'"}),
        pa.field("split", pa.string(), metadata={"doc": "route split: train, val or test"}),
        pa.field("route_id", pa.int32(), metadata={"doc": "route index within the split"}),
        pa.field(
            "seed",
            pa.int64(),
            metadata={"doc": "base seed of the rollout (episode streams derive from it)"},
        ),
        pa.field("t_s", pa.float64(), metadata={"doc": "time since route start, s"}),
        pa.field("zone", pa.int16(), metadata={"doc": "zone id of the true position (0 = none)"}),
        pa.field("truth_x_m", pa.float64(), metadata={"doc": "true x (east), m"}),
        pa.field("truth_y_m", pa.float64(), metadata={"doc": "true y (north), m"}),
        pa.field(
            "est_x_m", pa.float64(), metadata={"doc": "PF estimate x, m (NaN when not initialised)"}
        ),
        pa.field(
            "est_y_m", pa.float64(), metadata={"doc": "PF estimate y, m (NaN when not initialised)"}
        ),
        pa.field(
            "err_m",
            pa.float64(),
            metadata={"doc": "position error |est - truth|, m (NaN when not initialised)"},
        ),
        pa.field("lost", pa.bool_(), metadata={"doc": f"not initialised, or err_m > d_lost ({D_LOST_M:g} m)"}),
        pa.field(
            "pf_initialized", pa.bool_(), metadata={"doc": "filter initialised after this step"}
        ),
        pa.field(
            "decision",
            pa.bool_(),
            metadata={"doc": "the selector chose this step's sensors (False in bootstrap)"},
        ),
        pa.field(
            "covered",
            pa.bool_(),
            metadata={"doc": "some *active* sensor geometrically covers the truth"},
        ),
        pa.field(
            "observable",
            pa.bool_(),
            metadata={"doc": "M_t: some sensor (any) geometrically covers the truth"},
        ),
        pa.field(
            "action", pa.int64(), metadata={"doc": "bitmask of active sensors (bit k = sensor k; up to 63 sensors)"}
        ),
        pa.field(
            "detected", pa.int64(), metadata={"doc": "bitmask of active sensors that detected"}
        ),
        pa.field("n_measurements", pa.int16(), metadata={"doc": "detections passed to the filter"}),
        pa.field("n_missed", pa.int16(), metadata={"doc": "missed-detection updates applied"}),
        pa.field(
            "gated", pa.int16(), metadata={"doc": "detections rejected by the Mahalanobis gate"}
        ),
        pa.field("resampled", pa.bool_(), metadata={"doc": "systematic resampling happened"}),
        pa.field(
            "diverged",
            pa.bool_(),
            metadata={"doc": "filter declared diverged (re-bootstrap follows)"},
        ),
        pa.field(
            "h_prior_bits",
            pa.float64(),
            metadata={"doc": "Gaussian entropy after prediction, bits"},
        ),
        pa.field(
            "h_post_bits", pa.float64(), metadata={"doc": "Gaussian entropy after the update, bits"}
        ),
        pa.field(
            "ig_bits",
            pa.float64(),
            metadata={"doc": "realised information gain h_prior - h_post, bits"},
        ),
        pa.field("reward", pa.float64(), metadata={"doc": "M_t * clip(ig / log2(N_p), -1, 1)"}),
        pa.field(
            "select_time_s",
            pa.float64(),
            metadata={"doc": "wall time of the selection, s (per episode share)"},
        ),
    ]
)

DAYNIGHT_FIELDS = (
    pa.field("start_utc_s", pa.float64(), metadata={"doc": "day/night: episode start, POSIX seconds UTC"}),
    pa.field("sun_elevation_deg", pa.float64(),
             metadata={"doc": "day/night: geometric solar elevation at the layout's anchor at this step, deg"}),
    pa.field("illumination", pa.string(), metadata={"doc": "day/night: 'day', 'twilight' (civil) or 'night'"}),
)
"""The columns a step log has *only* with day/night on (``SimConfig.daynight``), after the
others. Only then, so the paper configuration's logs stay what they were (same files, same
checksums) and a log without them reads as day/night off; a comparison never mixes the two
(:func:`marinabench.evaluation.rollout.read_steps`)."""
STEP_SCHEMA_DAYNIGHT = pa.schema([*STEP_SCHEMA, *DAYNIGHT_FIELDS])
DAYNIGHT_COLUMNS = tuple(f.name for f in DAYNIGHT_FIELDS)

STEP_COLUMNS = tuple(STEP_SCHEMA.names)
EPISODE_KEYS = ("layout", "selector", "split", "route_id", "seed")
"""Columns that identify an episode; with ``t_s`` they identify a row."""


class SchemaError(ValueError):
    """A step table does not match :data:`STEP_SCHEMA`."""


def check_steps(table: pa.Table, source: str = "<steps>") -> pa.Table:
    """Validate that ``table`` has every column of :data:`STEP_SCHEMA` with a compatible type.

    Returns the table cast to the schema's types and column order (extra columns are dropped, but
    the day/night columns :data:`DAYNIGHT_COLUMNS` are kept when the table has all of them: the
    schema is then :data:`STEP_SCHEMA_DAYNIGHT`); raises :class:`SchemaError` naming ``source`` and
    the offending column.
    """
    missing = [n for n in STEP_COLUMNS if n not in table.column_names]
    if missing:
        raise SchemaError(f"{source}: missing step-log columns {missing}")
    schema = STEP_SCHEMA_DAYNIGHT if all(c in table.column_names for c in DAYNIGHT_COLUMNS) else STEP_SCHEMA
    cols = []
    for f in schema:
        col = table[f.name]
        if col.type != f.type:  # e.g. hive partition columns come back dictionary-encoded
            try:
                col = col.cast(f.type)
            except (pa.ArrowInvalid, pa.ArrowNotImplementedError):
                raise SchemaError(
                    f"{source}: column {f.name!r} has type {col.type}, expected {f.type}"
                ) from None
        cols.append(col)
    return pa.table(cols, schema=schema)
