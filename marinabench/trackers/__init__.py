"""Trackers behind one batched protocol (:mod:`marinabench.trackers.base`).

Built in: ``pf`` — the SIR particle filter of :mod:`marinabench.trackers.pf` (the default, the
paper's); ``ekf`` — an extended Kalman filter on the same measurement models
(:mod:`marinabench.trackers.gaussian`). Others plug in by ``module:attr`` or by an entry point
in the group ``marinabench.trackers`` (:mod:`marinabench.core.plugins`): the object is called as
``factory(sensors=sensors, config=sim_config)`` (``sensors``: the layout's sensor models, in slot
order; ``config``: the :class:`~marinabench.sim.simulation.SimConfig`) and must return a tracker.
"""

from __future__ import annotations

from marinabench.core.plugins import (
    TRACKER_GROUP,
    entry_point_version,
    is_target,
    resolve,
    target_sha256,
)
from marinabench.core.settings import ConfigError
from marinabench.trackers.base import TRACKER_METHODS, Measurements, Tracker
from marinabench.trackers.gaussian import EKFConfig, GaussianBelief, GaussianTracker
from marinabench.trackers.particle import ParticleTracker

BUILTIN_TRACKERS = ("pf", "ekf")


def _pf(sensors, config):
    return ParticleTracker(config.tracker, sensors)


def _ekf(sensors, config):
    return GaussianTracker(config.tracker, config.ekf, sensors)


_BUILTIN = {"pf": _pf, "ekf": _ekf}


def tracker_factory(name: str):
    """The factory of tracker ``name``: built in, ``module:attr``, or an entry point."""
    if name in _BUILTIN:
        return _BUILTIN[name]
    factory = resolve(TRACKER_GROUP, name, "tracker")
    if not callable(factory):
        raise ConfigError(name, "", f"tracker plug-in is a {type(factory).__name__}, not a class or function")
    return factory


def check_tracker(obj, name: str):
    """``obj`` if it has every method of the protocol, else a ConfigError naming what is missing."""
    missing = [m for m in TRACKER_METHODS if not callable(getattr(obj, m, None))]
    if missing:
        raise ConfigError(name, "", f"not a tracker: {type(obj).__name__} lacks {', '.join(missing)} "
                          "(see marinabench.trackers.base)")
    return obj


def build_tracker(config, sensors) -> Tracker:
    """The tracker ``config.tracker_name`` names, for ``sensors`` (a SimConfig ``config``)."""
    name = config.tracker_name
    factory = tracker_factory(name)
    if name in _BUILTIN:
        return factory(sensors, config)
    try:
        obj = factory(sensors=sensors, config=config)
    except ConfigError:
        raise
    except Exception as exc:
        raise ConfigError(name, "", f"tracker plug-in failed to build ({type(exc).__name__}: {exc})") from None
    return check_tracker(obj, name)


def tracker_record(name: str) -> dict:
    """What a comparison's manifest records about its tracker."""
    if name in _BUILTIN:
        return {"name": name, "source": "built-in"}
    if is_target(name):
        return {"name": name, "source": "target", "sha256": target_sha256(name)}
    return {"name": name, "source": "entry point", "distribution": entry_point_version(TRACKER_GROUP, name)}


__all__ = ["BUILTIN_TRACKERS", "EKFConfig", "GaussianBelief", "GaussianTracker", "Measurements", "ParticleTracker",
           "Tracker", "build_tracker", "check_tracker", "tracker_factory", "tracker_record"]
