"""`marinabench replay`: exact re-runs of logged episodes, checked against the log, drawn side by side."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pyarrow as pa
import pytest
from click.testing import CliRunner

from marinabench.cli import main
from marinabench.envs.marina import MarinaEnv
from tests.conftest import one_line_error


@pytest.fixture(scope="module")
def policy_run(tiny_routes, tmp_path_factory):
    """An untrained PPO saved as ``marinabench train`` saves one (model zip and normaliser)."""
    import pickle

    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    run = tmp_path_factory.mktemp("policy") / "run"
    run.mkdir()
    venv = VecNormalize(DummyVecEnv([lambda: MarinaEnv(routes=str(tiny_routes))]), norm_reward=False)
    PPO("MlpPolicy", venv, n_steps=16, batch_size=16, device="cpu", seed=0).save(run / "best_model.zip")
    (run / "best_model_vecnormalize.pkl").write_bytes(pickle.dumps(venv))
    return run


@pytest.fixture(scope="module")
def comparison(tiny_routes, policy_run, tmp_path_factory):
    """A comparison of three selectors (one a PPO policy) on two validation routes (this simulator)."""
    out = tmp_path_factory.mktemp("cmp") / "cmp"
    res = CliRunner().invoke(main, ["compare", "--layout", "nominal", "--routes", str(tiny_routes), "--split", "val",
                                    "--n-routes", "2", "--selectors", f"random,eig,pol={policy_run}", "--workers", "1",
                                    "--out", str(out), "--quiet"])
    assert res.exit_code == 0, res.output
    return out


def _route(comparison) -> tuple[int, float]:
    """The comparison's first route and its last step time."""
    from marinabench.evaluation.step_log import read_steps

    t = read_steps(comparison, columns=["route_id", "t_s"]).to_pandas()
    rid = int(t["route_id"].min())
    return rid, float(t[t.route_id == rid]["t_s"].max())


def _replay(*args):
    return CliRunner().invoke(main, ["replay", *map(str, args), "--quiet"])


def test_replay_still_and_gif(comparison, tmp_path):
    import imageio.v3 as iio

    rid, t_end = _route(comparison)
    png = tmp_path / "still.png"
    res = _replay(comparison, "--route", rid, "--selectors", "random,eig", "--still", min(10, t_end), "--width", 400,
                  "--out", png)
    assert res.exit_code == 0, res.output
    assert "checked against the log" in res.output
    img = iio.imread(png)
    assert img.shape[1] == 400 and img.shape[2] in (3, 4)
    gif = tmp_path / "sub" / "replay.gif"
    start, end = 2.0, min(9.0, t_end)
    res = _replay(comparison, "--route", rid, "--selectors", "eig,random", "--start-s", start, "--end-s", end,
                  "--width", 320, "--fps", 4, "--view", "track", "--out", gif)
    assert res.exit_code == 0, res.output
    frames = iio.imread(gif, index=None)
    assert frames.shape[0] == int(end - start) + 1 and frames.shape[2] == 320
    assert sorted(p.name for p in gif.parent.iterdir()) == ["replay.gif"]  # no temporary file left
    res = _replay(comparison, "--route", rid, "--still", 1, "--out", png)
    one_line_error(res, png, "--overwrite")
    res = _replay(comparison, "--route", rid, "--still", 1, "--out", png, "--overwrite")
    assert res.exit_code == 0, res.output


def test_replay_traces_are_frame_synchronised_and_match_the_log(comparison):
    from marinabench.evaluation.replay import (
        check_replay,
        logged_rows,
        open_comparison,
        replay_episode,
        selector_spec,
    )

    src = open_comparison(comparison)
    rid, _ = _route(comparison)
    traces = []
    for name in ("random", "eig", "pol"):
        trace, cols = replay_episode(src, selector_spec(src, name), rid)
        logged = logged_rows(src, name, rid)
        check_replay(cols, logged, name, rid, comparison)
        assert np.array_equal(cols["t_s"], logged["t_s"].to_numpy())
        traces.append(trace)
    for other in traces[1:]:
        assert np.array_equal(traces[0].arrays()["t_s"], other.arrays()["t_s"])
        assert np.array_equal(traces[0].arrays()["truth"], other.arrays()["truth"])


def test_replay_refuses_a_changed_policy_model(comparison, policy_run, tmp_path):
    import shutil

    moved = tmp_path / "run"
    shutil.copytree(policy_run, moved)
    cmp = tmp_path / "cmp"
    shutil.copytree(comparison, cmp)
    manifest = json.loads((cmp / "manifest.json").read_text())
    for sel in manifest["config"]["selectors"]:
        if sel["name"] == "pol":
            sel["path"] = str(moved)
    (cmp / "manifest.json").write_text(json.dumps(manifest))
    (moved / "best_model.zip").write_bytes((moved / "best_model.zip").read_bytes() + b"\0")
    rid, _ = _route(comparison)
    res = _replay(cmp, "--route", rid, "--selectors", "pol", "--still", 1, "--out", tmp_path / "x.png")
    one_line_error(res, "best_model.zip", "not the model selector 'pol' ran with")


def test_write_frames_is_atomic(tmp_path):
    from marinabench.cli.replay import write_frames

    frame = np.zeros((8, 8, 3), np.uint8)

    def broken():
        yield frame
        yield frame
        raise RuntimeError("drawing failed")

    out = tmp_path / "r.gif"
    with pytest.raises(RuntimeError):
        write_frames(out, broken(), 4, ".gif")
    assert list(tmp_path.iterdir()) == []
    out.write_bytes(b"old")
    with pytest.raises(RuntimeError):
        write_frames(out, broken(), 4, ".gif")
    assert out.read_bytes() == b"old" and [p.name for p in tmp_path.iterdir()] == ["r.gif"]


def _mp4_frames(path) -> np.ndarray:
    """Every frame of an MP4, decoded by imageio's ffmpeg plugin, as float (N, H, W, 3)."""
    import imageio.v2 as iio2

    reader = iio2.get_reader(path, format="FFMPEG")
    try:
        return np.stack(list(reader.iter_data())).astype(float)
    finally:
        reader.close()


def test_write_frames_mp4_is_atomic_and_pads_to_even(tmp_path, monkeypatch):
    pytest.importorskip("imageio_ffmpeg")
    import imageio.v2

    from marinabench.cli.replay import write_frames

    rng = np.random.default_rng(0)
    frame = np.zeros((37, 51, 3), np.uint8)  # odd both ways: yuv420p needs even sizes
    stripes = (np.arange(51) // 4) % 2 == 0  # 4 px stripes: scaling to even instead would shift them
    frame[:, stripes] = (200, 30, 30)
    frame[:, ~stripes] = (20, 40, 220)
    frame[-1] = (0, 200, 0)

    def broken():
        yield frame
        yield frame
        raise RuntimeError("drawing failed")

    names = []
    real = imageio.v2.get_writer

    def spy(path, *a, **kw):
        names.append(Path(path).name)
        return real(path, *a, **kw)

    monkeypatch.setattr(imageio.v2, "get_writer", spy)
    out = tmp_path / "r.mp4"
    with pytest.raises(RuntimeError):
        write_frames(out, broken(), 4, ".mp4")
    assert list(tmp_path.iterdir()) == []  # the partial file is removed
    out.write_bytes(b"old")
    with pytest.raises(RuntimeError):
        write_frames(out, broken(), 4, ".mp4")
    assert out.read_bytes() == b"old" and [p.name for p in tmp_path.iterdir()] == ["r.mp4"]
    frames = [np.clip(frame.astype(int) + rng.integers(-3, 4, frame.shape), 0, 255).astype(np.uint8)
              for _ in range(5)]
    assert write_frames(out, iter(frames), 5, ".mp4") == 5  # replaces the old file
    assert all(n.startswith(".r.") and n.endswith(".tmp.mp4") for n in names) and len(set(names)) == 3
    assert [p.name for p in tmp_path.iterdir()] == ["r.mp4"]
    back = _mp4_frames(out)
    assert back.shape == (5, 38, 52, 3)  # padded by one row and one column, not scaled
    assert np.abs(back[:, :37, :51] - frame).mean() < 6  # about 2 (lossy); scaled to 52 x 38: about 22
    assert np.abs(back[:, 37, 1:50] - (0, 200, 0)).mean() < 20  # the padding repeats the last row
    assert np.abs(back[:, 2:34, 51] - (200, 30, 30)).mean() < 20  # ... and the last column
    with pytest.raises(Exception, match="no frames"):
        write_frames(out, iter([]), 5, ".mp4")
    assert [p.name for p in tmp_path.iterdir()] == ["r.mp4"] and _mp4_frames(out).shape[0] == 5


def test_replay_mp4_reads_back_as_the_stills(comparison, tmp_path):
    """An MP4 from `replay` has the window's frames, the renderer's size, and each frame is the
    still of its step up to the lossy compression; only what moved tells frames apart, so that is
    where the order is checked."""
    pytest.importorskip("imageio_ffmpeg")
    import imageio.v3 as iio

    rid, t_end = _route(comparison)
    start, end = 2.0, min(7.0, t_end)
    window = ["--route", rid, "--selectors", "eig,random", "--start-s", start, "--end-s", end, "--width", 321,
              "--view", "track"]
    stills = {}
    for t in (start, end):
        png = tmp_path / f"still{t:g}.png"
        res = _replay(comparison, *window, "--still", t, "--out", png)
        assert res.exit_code == 0, res.output
        stills[t] = iio.imread(png)[..., :3].astype(float)
    h, w = stills[start].shape[:2]
    assert w == 320 and h % 2 == 0  # the renderer rounds the width down to even; its height is even

    mp4 = tmp_path / "v" / "replay.mp4"
    res = _replay(comparison, *window, "--fps", 4, "--out", mp4)
    assert res.exit_code == 0, res.output
    n = int(end - start) + 1
    assert f"{w}x{h} px, {n} frames" in res.output
    frames = _mp4_frames(mp4)
    assert frames.shape == (n, h, w, 3)
    assert sorted(p.name for p in mp4.parent.iterdir()) == ["replay.mp4"]  # no temporary file left
    moved = np.abs(stills[start] - stills[end]).max(-1) > 64
    assert moved.sum() > 50
    for frame, t, other in ((frames[0], start, end), (frames[-1], end, start)):
        assert np.abs(frame - stills[t]).mean() < 4  # lossy H.264, yuv420p: about 2 here
        assert np.abs(frame - stills[t])[moved].mean() < 0.5 * np.abs(frame - stills[other])[moved].mean()

    res = _replay(comparison, *window, "--out", mp4)
    one_line_error(res, mp4, "--overwrite")
    res = _replay(comparison, *window, "--every", int(end - start), "--out", mp4, "--overwrite")
    assert res.exit_code == 0, res.output
    frames = _mp4_frames(mp4)
    assert frames.shape == (2, h, w, 3) and np.abs(frames[1] - stills[end]).mean() < 4
    assert sorted(p.name for p in mp4.parent.iterdir()) == ["replay.mp4"]


def _tamper(comparison: Path, dest: Path, column: str, step: int, change) -> tuple[Path, int]:
    """A copy of ``comparison`` whose eig log has ``column`` changed at the ``step``-th step of the
    first route where the filter is initialised (the chunk rewritten with a valid record, so only
    the re-run can notice); returns it and the step's index in the episode."""
    import shutil

    from marinabench.evaluation.step_log import chunk_path, write_chunk

    shutil.copytree(comparison, dest)
    part = chunk_path(dest, "nominal", "eig", 0)
    import pyarrow.parquet as pq

    table = pq.read_table(part)
    rid = int(np.min(table["route_id"].to_numpy()))
    rows = np.flatnonzero(table["route_id"].to_numpy() == rid)
    order = rows[np.argsort(table["t_s"].to_numpy()[rows])]
    tracked = np.flatnonzero(table["pf_initialized"].to_numpy()[order])
    step = int(tracked[step])
    i = int(order[step])
    values = table[column].to_numpy(zero_copy_only=False).copy()
    values[i] = change(values[i])
    table = table.set_column(table.schema.get_field_index(column), column,
                             pa.array(values, type=table.schema.field(column).type))
    write_chunk(part, table.replace_schema_metadata(pq.read_schema(part).metadata))
    return dest, step


@pytest.mark.parametrize("column, change, step", [("action", lambda v: v ^ 0b11, 7), ("err_m", lambda v: v + 1e-3, 9),
                                                  ("lost", lambda v: not v, 5)])
def test_replay_refuses_a_log_it_does_not_reproduce(comparison, tmp_path, column, change, step):
    rid, _ = _route(comparison)
    bad, step = _tamper(comparison, tmp_path / "bad", column, step, change)
    res = _replay(bad, "--route", rid, "--selectors", "eig", "--still", 1, "--out", tmp_path / "x.png")
    line = one_line_error(res, f"column {column!r}", f"step {step} ", "refusing")
    assert re.search(rf"route {rid}, selector 'eig'", line)
    if column == "err_m":
        assert "tolerance 1e-07" in line
    assert not (tmp_path / "x.png").exists()


def test_replay_accepts_float_differences_within_tolerance(comparison, tmp_path):
    rid, _ = _route(comparison)
    ok, _ = _tamper(comparison, tmp_path / "ok", "err_m", 9, lambda v: v + 1e-9)
    res = _replay(ok, "--route", rid, "--selectors", "eig", "--still", 1, "--out", tmp_path / "x.png")
    assert res.exit_code == 0, res.output


def test_replay_refuses_another_simulator_version(comparison, tmp_path):
    import shutil

    from marinabench.sim.simulation import SIM_VERSION

    old = tmp_path / "old"
    shutil.copytree(comparison, old)
    manifest = json.loads((old / "manifest.json").read_text())
    manifest["config"]["sim_version"] = SIM_VERSION - 1
    (old / "manifest.json").write_text(json.dumps(manifest))
    rid, _ = _route(comparison)
    res = _replay(old, "--route", rid, "--still", 1, "--out", tmp_path / "x.png")
    one_line_error(res, f"simulator version {SIM_VERSION - 1}", f"version {SIM_VERSION}", "cannot be re-run exactly")


def test_replay_mp4_needs_the_video_extra(comparison, tmp_path, monkeypatch):
    import importlib.util

    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None if name == "imageio_ffmpeg" else real(name, *a))
    rid, _ = _route(comparison)
    res = _replay(comparison, "--route", rid, "--out", tmp_path / "r.mp4")
    one_line_error(res, "imageio-ffmpeg", "pip install 'marinabench[video]'")


@pytest.mark.parametrize("args, words", [
    (["--selectors", "nope"], ["no selector 'nope'", "random, eig"]),
    (["--selectors", "eig,eig"], ["duplicate"]),
    (["--route", "999"], ["route 999 is not in this comparison"]),
    (["--layout", "estuary"], ["no layout 'estuary'"]),
    (["--out", "{tmp}/r.avi"], ["unknown video format", ".avi"]),
    (["--still", "3", "--out", "{tmp}/r.gif"], ["--still writes a PNG"]),
    (["--start-s", "9", "--end-s", "3"], ["--end-s 3 must be after --start-s 9"]),
    (["--start-s", "99999"], ["--start-s 99999", "ends at"]),
    (["--still", "99999", "--out", "{tmp}/r.png"], ["--still 99999", "runs from 0 to"]),
    (["--width", "170"], ["too small for 3 column(s)", "at least 264 px"]),
    (["--start-s", "2.3", "--end-s", "2.6"], ["--start-s 2.3 --end-s 2.6", "no step of route"]),
])
def test_replay_bad_input_is_one_line(comparison, tmp_path, args, words):
    rid, _ = _route(comparison)
    base = {"--route": str(rid), "--out": str(tmp_path / "r.gif")}
    args = [a.replace("{tmp}", str(tmp_path)) for a in args]
    for k in list(base):
        if k in args:
            del base[k]
    res = _replay(comparison, *[x for kv in base.items() for x in kv], *args)
    one_line_error(res, *words)


def test_replay_needs_a_comparison(tmp_path):
    res = _replay(tmp_path, "--route", 0, "--out", tmp_path / "r.gif")
    one_line_error(res, "not a comparison folder")
