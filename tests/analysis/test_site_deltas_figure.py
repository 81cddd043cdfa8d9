"""The per-site Δ figure of the zero-shot evaluation (figures.plot_site_deltas)."""

import numpy as np
import pandas as pd
import pytest

from marinabench.analysis.figures import plot_site_deltas


def _tost(sites=("nominal", "gen-a", "gen-b")):
    rng = np.random.default_rng(0)
    rows = []
    for s in sites:
        for zone in (1, 2, 3):
            for metric in ("rmse_m", "lost_pct"):
                d = float(rng.normal(0.5, 1.0))
                rows.append({"candidate": "set", "layout": s, "zone": zone, "metric": metric, "mean_delta": d,
                             "tost_ci_low": d - 0.7, "tost_ci_high": d + 0.7, "n_sensors": 5})
    rows.append({**rows[0], "candidate": "set-last"})
    return pd.DataFrame(rows)


def test_plot_site_deltas_writes_a_png(tmp_path):
    from PIL import Image

    out = plot_site_deltas(_tost(), tmp_path / "d.png", candidate="set")
    with Image.open(out) as im:
        w, h = im.size
    assert w > 500 and h > 500
    assert not list(tmp_path.glob(".*tmp*"))  # written atomically, no temporary left


def test_plot_site_deltas_missing_zone_value_is_skipped(tmp_path):
    t = _tost()
    t.loc[(t.layout == "gen-a") & (t.zone == 3), ["mean_delta", "tost_ci_low", "tost_ci_high"]] = np.nan
    assert plot_site_deltas(t, tmp_path / "d.png", candidate="set").is_file()


def test_plot_site_deltas_refuses_nothing_to_draw(tmp_path):
    with pytest.raises(ValueError, match="no rmse_m"):
        plot_site_deltas(_tost(), tmp_path / "d.png", candidate="nope")
