"""Day and night for cameras: the sun's elevation at a site and time, the illumination
class it gives, and how a camera's detection probability and pixel noise follow it.

**Solar elevation** (:func:`solar_elevation_deg`): NOAA's solar-position equations (the
"General Solar Position Calculations" / NOAA solar calculator spreadsheet, after Meeus,
*Astronomical Algorithms*): declination and equation of time from the Julian century, the hour
angle from the true solar time at the site's longitude, then the geometric elevation, plus an
optional standard atmospheric refraction. Accurate to about 0.01° for 1900–2100, far below what
matters here; no network, no ephemeris files.

**Illumination** (:func:`illumination`): ``day`` when the sun is above the horizon (elevation >
−0.833°, the sunrise/sunset convention: upper limb with refraction), ``twilight`` down to civil
dusk (−6°), ``night`` below.

**Cameras** (:class:`DaylightSettings`, :func:`camera_factors`): the detection probability and
the pixel noise σ are multiplied by factors that are 1 in daylight, change linearly across civil
twilight and are constant at night (defaults: p_d × 0.15 and σ × 3 at night — a visible-light
camera with harbour lighting only). LiDARs are active sensors and are unaffected.

**Episodes in time** (:class:`DayNight`, ``SimConfig.daynight``): with ``time_of_day`` other than
``off`` every episode starts at a UTC instant — ``fixed:HH:MM`` on ``date``, or ``uniform`` over the
24 h of ``date`` (whole seconds, drawn from the episode's keyed clock stream
:func:`marinabench.core.rng.clock_key`, so every selector of an episode starts at the same time) — and
step ``t`` happens at ``start + t·dt``. The simulator (:mod:`marinabench.sim.simulation`) takes the sun's
elevation at the layout's anchor for every step and scales each camera's p_d and σ_px by
:func:`camera_factors`; the tracker, the observation's expected p_d and the belief-based
selectors use the same factors (they know the illumination as they know p_d).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from datetime import UTC, date, datetime

import numpy as np

from marinabench.core import rng
from marinabench.core.settings import check

__all__ = ["DEFAULT_DATE", "DayNight", "DaylightSettings", "ILLUMINATION_CLASSES", "camera_factors", "darkness",
           "illumination", "illumination_codes", "julian_day", "parse_time_of_day", "solar_declination_deg",
           "solar_elevation_deg", "solar_time_minutes"]

SUNRISE_ELEVATION_DEG = -0.833
"""The sun's centre at sunrise/sunset: its upper limb on the horizon, with standard refraction."""
CIVIL_DUSK_DEG = -6.0
"""End of civil twilight."""
ILLUMINATION_CLASSES = ("day", "twilight", "night")


def julian_day(when) -> np.ndarray:
    """Julian day of UTC instants: a :class:`datetime` (naive = UTC), an array of them, or
    POSIX seconds (float array)."""
    if isinstance(when, datetime):
        when = when.replace(tzinfo=UTC) if when.tzinfo is None else when
        return np.asarray(when.timestamp() / 86400.0 + 2440587.5)
    arr = np.asarray(when)
    if arr.dtype == object:
        return np.vectorize(lambda w: float(julian_day(w)))(arr)
    return arr.astype(float) / 86400.0 + 2440587.5


def _sun(jd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Declination (rad) and equation of time (minutes) at Julian days ``jd`` (NOAA)."""
    t = (np.asarray(jd, float) - 2451545.0) / 36525.0
    l0 = np.radians((280.46646 + t * (36000.76983 + t * 0.0003032)) % 360.0)
    m = np.radians(357.52911 + t * (35999.05029 - 0.0001537 * t))
    e = 0.016708634 - t * (0.000042037 + 0.0000001267 * t)
    c = (np.sin(m) * (1.914602 - t * (0.004817 + 0.000014 * t)) + np.sin(2 * m) * (0.019993 - 0.000101 * t)
         + np.sin(3 * m) * 0.000289)
    omega = np.radians(125.04 - 1934.136 * t)
    lam = np.radians(np.degrees(l0) + c - 0.00569 - 0.00478 * np.sin(omega))
    eps0 = 23.0 + (26.0 + (21.448 - t * (46.815 + t * (0.00059 - t * 0.001813))) / 60.0) / 60.0
    eps = np.radians(eps0 + 0.00256 * np.cos(omega))
    decl = np.arcsin(np.sin(eps) * np.sin(lam))
    y = np.tan(eps / 2) ** 2
    eqtime = 4.0 * np.degrees(y * np.sin(2 * l0) - 2 * e * np.sin(m) + 4 * e * y * np.sin(m) * np.cos(2 * l0)
                              - 0.5 * y * y * np.sin(4 * l0) - 1.25 * e * e * np.sin(2 * m))
    return decl, eqtime


def solar_declination_deg(when) -> np.ndarray:
    """The sun's declination, degrees, at UTC instants ``when`` (see :func:`julian_day`)."""
    return np.degrees(_sun(julian_day(when))[0])


def _refraction_deg(elev_deg: np.ndarray) -> np.ndarray:
    """NOAA's approximate atmospheric refraction correction, degrees."""
    h = np.asarray(elev_deg, float)
    te = np.tan(np.radians(np.clip(h, -89.0, 89.0)))
    with np.errstate(divide="ignore", invalid="ignore"):
        high = (58.1 / te - 0.07 / te**3 + 0.000086 / te**5) / 3600.0
    mid = (1735.0 + h * (-518.2 + h * (103.4 + h * (-12.79 + h * 0.711)))) / 3600.0
    low = (-20.772 / te) / 3600.0
    return np.where(h > 85.0, 0.0, np.where(h > 5.0, high, np.where(h > -0.575, mid, low)))


def solar_elevation_deg(lon_deg, lat_deg, when, refraction: bool = False) -> np.ndarray:
    """Elevation of the sun's centre above the horizon, degrees, at (lon, lat) and UTC ``when``
    (broadcast together). Geometric unless ``refraction``."""
    jd = julian_day(when)
    decl, eqtime = _sun(jd)
    minutes_utc = (np.asarray(jd, float) - 0.5) % 1.0 * 1440.0
    tst = (minutes_utc + eqtime + 4.0 * np.asarray(lon_deg, float)) % 1440.0
    ha = np.radians(tst / 4.0 - 180.0)
    lat = np.radians(np.asarray(lat_deg, float))
    cos_zen = np.clip(np.sin(lat) * np.sin(decl) + np.cos(lat) * np.cos(decl) * np.cos(ha), -1.0, 1.0)
    elev = 90.0 - np.degrees(np.arccos(cos_zen))
    return elev + _refraction_deg(elev) if refraction else elev


def solar_time_minutes(lon_deg, when) -> np.ndarray:
    """True (apparent) local solar time at longitude ``lon_deg`` and UTC ``when``, minutes in
    [0, 1440): 720 at solar noon (the sun's highest), 0 at solar midnight (NOAA)."""
    jd = julian_day(when)
    _, eqtime = _sun(jd)
    minutes_utc = (np.asarray(jd, float) - 0.5) % 1.0 * 1440.0
    return (minutes_utc + eqtime + 4.0 * np.asarray(lon_deg, float)) % 1440.0


def illumination(elev_deg) -> np.ndarray:
    """``day`` / ``twilight`` / ``night`` for solar elevations (degrees; see the module docstring)."""
    e = np.asarray(elev_deg, float)
    return np.where(e > SUNRISE_ELEVATION_DEG, "day", np.where(e > CIVIL_DUSK_DEG, "twilight", "night"))


@dataclass(frozen=True)
class DaylightSettings:
    """How cameras degrade from day to night (multipliers of their ``p_detect`` and ``pixel_sigma_px``)."""

    night_pd_factor: float = 0.15
    """p_d multiplier at night (sun below civil dusk); 1 in daylight, linear across twilight."""
    night_sigma_factor: float = 3.0
    """Pixel-noise σ multiplier at night; 1 in daylight, linear across twilight."""

    def validate(self) -> None:
        check(0.0 <= self.night_pd_factor <= 1.0, "night_pd_factor", "must be in [0, 1]")
        check(self.night_sigma_factor >= 1.0, "night_sigma_factor", "must be >= 1 (noise does not fall at night)")


def illumination_codes(elev_deg) -> np.ndarray:
    """Index into :data:`ILLUMINATION_CLASSES` (0 day, 1 twilight, 2 night) → int8, same thresholds
    as :func:`illumination`."""
    e = np.asarray(elev_deg, float)
    return np.where(e > SUNRISE_ELEVATION_DEG, 0, np.where(e > CIVIL_DUSK_DEG, 1, 2)).astype(np.int8)


def darkness(elev_deg) -> np.ndarray:
    """0 in daylight (sun above the sunrise elevation), 1 at night (below civil dusk), linear in
    elevation across civil twilight: the weight of the night factors in :func:`camera_factors`."""
    e = np.asarray(elev_deg, float)
    return np.clip((SUNRISE_ELEVATION_DEG - e) / (SUNRISE_ELEVATION_DEG - CIVIL_DUSK_DEG), 0.0, 1.0)


def camera_factors(elev_deg, settings: DaylightSettings | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(p_d factor, σ factor) of a camera at solar elevations ``elev_deg``: 1 above the sunrise
    elevation, the night values below civil dusk, linear in elevation between. The night values
    may be arrays that broadcast against ``elev_deg`` (one per camera)."""
    s = settings or DaylightSettings()
    dark = darkness(elev_deg)
    return 1.0 + dark * (s.night_pd_factor - 1.0), 1.0 + dark * (s.night_sigma_factor - 1.0)


DEFAULT_DATE = "2026-03-20"
"""UTC date of the episodes' start times when none is given: the March equinox of 2026, when day
and night are each about half of the 24 h at every latitude, so ``uniform`` start times give the
day and night classes about equal weight (civil twilight ≈ 2 × 25 min at 35° N)."""
TIME_OF_DAY_FORMS = "off, fixed:HH:MM (UTC) or uniform"
N_TIME_FEATURES = 2
"""Time-of-day features the observation gains with day/night on (:mod:`marinabench.sim.features`)."""


def parse_time_of_day(text: str) -> tuple[str, int | None]:
    """``off`` / ``uniform`` / ``fixed:HH:MM`` → (mode, minutes after 00:00 UTC or None); a
    ValueError says what is wrong in one line."""
    if not isinstance(text, str):
        raise ValueError(f"expected {TIME_OF_DAY_FORMS}, got {text!r}")
    t = text.strip()
    if t in ("off", "uniform"):
        return t, None
    if not t.startswith("fixed:"):
        raise ValueError(f"{text!r}: expected {TIME_OF_DAY_FORMS}")
    hhmm = t.removeprefix("fixed:")
    parts = hhmm.split(":")
    if len(parts) != 2 or not all(p.isdigit() and len(p) == 2 for p in parts):
        raise ValueError(f"{text!r}: the time must be HH:MM (two digits each, UTC), e.g. fixed:21:30")
    hh, mm = int(parts[0]), int(parts[1])
    if hh > 23 or mm > 59:
        raise ValueError(f"{text!r}: {hhmm} is not a time of day (HH 00-23, MM 00-59)")
    return "fixed", hh * 60 + mm


def parse_date(text: str) -> date:
    """``YYYY-MM-DD`` → a :class:`datetime.date` (1900–2100, where the solar equations hold); a
    ValueError says what is wrong."""
    if not isinstance(text, str):
        raise ValueError(f"expected a date YYYY-MM-DD, got {text!r}")
    try:
        if not re.fullmatch(r"\d{4}-\d{2}-\d{2}", text.strip()):
            raise ValueError
        d = date.fromisoformat(text.strip())
    except ValueError:
        raise ValueError(f"{text!r} is not a date YYYY-MM-DD (e.g. {DEFAULT_DATE})") from None
    if not 1900 <= d.year <= 2100:
        raise ValueError(f"{text!r}: outside 1900-2100, where the solar-position equations hold")
    return d


@dataclass(frozen=True)
class DayNight:
    """Day and night in the simulation (``SimConfig.daynight``; off by default: the paper's
    configuration). See the module docstring; a camera of the layout may set its own night factors
    (``CameraSpec.night_pd_factor`` / ``night_sigma_factor``), which override the two here."""

    time_of_day: str = "off"
    """``off`` (no clock: cameras as in the paper, no time features), ``fixed:HH:MM`` (every episode
    starts at HH:MM UTC on ``date``) or ``uniform`` (start uniform over the 24 h of ``date``, UTC,
    whole seconds, from the episode's keyed clock stream)."""
    date: str = DEFAULT_DATE
    """UTC date of the episodes' start, ``YYYY-MM-DD`` (see :data:`DEFAULT_DATE`)."""
    night_pd_factor: float = DaylightSettings.night_pd_factor
    """Camera p_d multiplier at night (1 in daylight, linear across civil twilight); in [0, 1]."""
    night_sigma_factor: float = DaylightSettings.night_sigma_factor
    """Camera pixel-noise σ multiplier at night (1 in daylight, linear across civil twilight); >= 1."""

    def validate(self) -> None:
        try:
            parse_time_of_day(self.time_of_day)
        except ValueError as exc:
            check(False, "time_of_day", str(exc))
        try:
            parse_date(self.date)
        except ValueError as exc:
            check(False, "date", str(exc))
        DaylightSettings(self.night_pd_factor, self.night_sigma_factor).validate()

    @property
    def enabled(self) -> bool:
        """Whether episodes have a clock (``time_of_day`` is not ``off``)."""
        return parse_time_of_day(self.time_of_day)[0] != "off"

    @property
    def settings(self) -> DaylightSettings:
        """The site-wide camera factors."""
        return DaylightSettings(self.night_pd_factor, self.night_sigma_factor)

    def start_utc_s(self, clock_keys) -> np.ndarray:
        """Start instants (POSIX seconds, UTC) of the episodes with clock-stream keys ``clock_keys``
        (E,) uint64 (:func:`marinabench.core.rng.clock_key`); NaN when off."""
        keys = np.atleast_1d(np.asarray(clock_keys, np.uint64))
        mode, minutes = parse_time_of_day(self.time_of_day)
        if mode == "off":
            return np.full(keys.shape, np.nan)
        d = parse_date(self.date)
        midnight = datetime(d.year, d.month, d.day, tzinfo=UTC).timestamp()
        if mode == "fixed":
            return np.full(keys.shape, midnight + 60.0 * minutes)
        u = rng.keyed_uniforms(keys, 0, 1, CLOCK_SUBSTREAM_START)[:, 0]
        return midnight + np.floor(u * 86400.0)


CLOCK_SUBSTREAM_START = 0
"""Substream of the clock stream that draws a ``uniform`` start time (counter 0)."""

