"""Solar elevation (NOAA equations) against closed forms and an independent formula; camera factors."""

from __future__ import annotations

from datetime import datetime, timedelta

import numpy as np
import pytest

from marinabench.sensing import daylight as dl


def test_declination_at_the_solstices_and_equinox():
    # 2026: June solstice 21 Jun 08:24 UTC, December solstice 21 Dec 20:50 UTC, March equinox 20 Mar 14:46 UTC.
    assert float(dl.solar_declination_deg(datetime(2026, 6, 21, 8, 24))) == pytest.approx(23.436, abs=0.01)
    assert float(dl.solar_declination_deg(datetime(2026, 12, 21, 20, 50))) == pytest.approx(-23.436, abs=0.01)
    assert float(dl.solar_declination_deg(datetime(2026, 3, 20, 14, 46))) == pytest.approx(0.0, abs=0.01)


def test_noon_elevation_is_90_minus_latitude_plus_declination():
    # Solar noon: the elevation's maximum over the day equals 90 - |lat - decl| (closed form).
    for lon, lat, day in ((33.99, 34.98, datetime(2026, 6, 21)), (-8.84, 41.69, datetime(2026, 12, 1)),
                          (151.2, -33.9, datetime(2026, 3, 1))):
        t = np.array([(day + timedelta(minutes=m)).timestamp() for m in range(0, 1440)])
        e = dl.solar_elevation_deg(lon, lat, t)
        k = int(np.argmax(e))
        decl = float(dl.solar_declination_deg(t[k]))
        assert e[k] == pytest.approx(90.0 - abs(lat - decl), abs=0.02)
        # ... near local solar noon: 12:00 - lon/15 h, within the equation of time (< 17 min)
        noon_min = 720.0 - 4.0 * lon
        assert abs((k - noon_min + 720) % 1440 - 720) <= 17


def test_against_the_astronomical_almanacs_sidereal_time_formulation():
    """The Astronomical Almanac's low-precision sun (right ascension and Greenwich mean sidereal
    time, not the equation of time; ~0.01 deg for 1950-2050): the elevations agree to 0.03 deg."""
    rng = np.random.default_rng(0)
    t = rng.uniform(datetime(2000, 1, 1).timestamp(), datetime(2040, 1, 1).timestamp(), 5000)
    lon, lat = rng.uniform(-180, 180, t.size), rng.uniform(-66, 66, t.size)
    n = t / 86400.0 + 2440587.5 - 2451545.0
    mean_lon = np.radians(280.460 + 0.9856474 * n)
    g = np.radians(357.528 + 0.9856003 * n)
    ecl = mean_lon + np.radians(1.915 * np.sin(g) + 0.020 * np.sin(2 * g))
    eps = np.radians(23.439 - 0.0000004 * n)
    decl = np.arcsin(np.sin(eps) * np.sin(ecl))
    ra = np.arctan2(np.cos(eps) * np.sin(ecl), np.cos(ecl))
    gmst_deg = (280.46061837 + 360.98564736629 * n) % 360.0
    ha = np.radians(gmst_deg + lon) - ra
    la = np.radians(lat)
    almanac = np.degrees(np.arcsin(np.sin(la) * np.sin(decl) + np.cos(la) * np.cos(decl) * np.cos(ha)))
    assert np.max(np.abs(dl.solar_elevation_deg(lon, lat, t) - almanac)) < 0.03


def test_sunrise_at_the_equator_on_the_equinox():
    # lon 0, lat 0, 2026-03-20: sunrise (-0.833 deg) a few minutes after 06:00 UTC (equation of time ~ -7.5 min).
    day = datetime(2026, 3, 20)
    t = np.array([(day + timedelta(seconds=s)).timestamp() for s in range(5 * 3600, 7 * 3600, 10)])
    e = dl.solar_elevation_deg(0.0, 0.0, t)
    rise = (t[np.argmax(e > dl.SUNRISE_ELEVATION_DEG)] - day.timestamp()) / 60.0
    assert 360.0 + 3.0 <= rise <= 360.0 + 12.0


def test_illumination_classes_and_camera_factors():
    e = np.array([30.0, 0.0, -0.833, -3.0, -6.0, -20.0])
    assert list(dl.illumination(e)) == ["day", "day", "twilight", "twilight", "night", "night"]
    pd_f, sg_f = dl.camera_factors(e)
    assert pd_f[0] == pd_f[1] == 1.0 and sg_f[0] == 1.0
    assert pd_f[-1] == pytest.approx(0.15) and sg_f[-1] == pytest.approx(3.0) and pd_f[-2] == pytest.approx(0.15)
    mid = (dl.SUNRISE_ELEVATION_DEG + dl.CIVIL_DUSK_DEG) / 2
    p_mid, s_mid = dl.camera_factors(mid)
    assert float(p_mid) == pytest.approx((1 + 0.15) / 2) and float(s_mid) == pytest.approx(2.0)
    assert np.all(np.diff(dl.camera_factors(np.linspace(10, -10, 50))[0]) <= 0)  # darker: never more p_d


def test_refraction_lifts_the_sun_near_the_horizon():
    t = datetime(2026, 6, 21, 4, 0).timestamp()
    geo, app = dl.solar_elevation_deg(33.99, 34.98, t), dl.solar_elevation_deg(33.99, 34.98, t, refraction=True)
    assert 0.0 < float(app - geo) < 0.7
