"""Fault injection on tiny comparisons: killed runs, damaged chunks, locks, Ctrl-C, read-only folders.

Each case works on a copy of one small reference comparison (12 routes x 2 selectors, one route
per chunk) and checks the exit code, that the message is one line without a traceback, and that
the rows after recovery equal the uninterrupted reference.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
from click.testing import CliRunner

from marinabench.cli import main
from marinabench.core.io import folder_lock
from marinabench.evaluation.step_log import check_chunks, read_steps, record_path

REPO = Path(__file__).resolve().parents[2]
FAST = "always-on,random"
"""Cheap selectors (the reference); SLOW ones make a chunk last long enough to interrupt."""
SLOW = "eig,myopic"
N_CHUNKS = 24  # 12 train routes x 2 selectors, chunk size 1


def _args(routes, out, selectors=FAST, workers=1):
    return ["compare", "--layout", "nominal", "--routes", str(routes), "--split", "train", "--selectors", selectors,
            "--chunk-size", "1", "--workers", str(workers), "--out", str(out), "--quiet"]


def _invoke(args):
    res = CliRunner().invoke(main, args)
    return res.exit_code, res.output


def _table(out, files=None) -> pd.DataFrame:
    df = read_steps(out, files=files).to_pandas().drop(columns="select_time_s")
    for c in ("layout", "selector"):
        df[c] = df[c].astype(str)
    return df.sort_values(["layout", "selector", "route_id", "t_s"]).reset_index(drop=True)


def _one_line(text: str) -> str:
    assert "Traceback" not in text, text
    lines = [ln for ln in text.splitlines() if ln.strip()]
    assert len(lines) == 1, text
    return lines[0]


def _parts(out) -> list[Path]:
    return sorted((Path(out) / "steps").rglob("part-*.parquet"))


def _checks(out):
    return check_chunks(out, json.loads((Path(out) / "manifest.json").read_text())["config"], None)


@pytest.fixture(scope="module")
def reference(tiny_routes, tmp_path_factory):
    """An uninterrupted comparison and its rows."""
    out = tmp_path_factory.mktemp("faults") / "ref"
    code, text = _invoke(_args(tiny_routes, out))
    assert code == 0, text
    assert len(_parts(out)) == N_CHUNKS
    return out, _table(out)


@pytest.fixture()
def copy(reference, tmp_path):
    out = tmp_path / "cmp"
    shutil.copytree(reference[0], out)
    return out


def _spawn(args, **kw):
    env = dict(os.environ, PYTHONPATH=str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    return subprocess.Popen([sys.executable, "-m", "marinabench.cli", *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env, **kw)


def _wait_for_parts(proc, out, n, timeout_s=60.0):
    start = time.monotonic()
    while len(_parts(out)) < n:
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() - start < timeout_s, "no chunk was written in time"
        time.sleep(0.02)


# ----------------------------------------------------------------------------- kills and resume
def test_killed_run_resumes_to_identical_rows(tiny_routes, reference, tmp_path):
    out = tmp_path / "killed"
    proc = _spawn(_args(tiny_routes, out, workers=2), start_new_session=True)
    try:
        _wait_for_parts(proc, out, 3)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)  # the whole run dies at once (workers too), like a crash
        proc.communicate(timeout=30)
    assert 3 <= len(_parts(out)) < N_CHUNKS
    code, text = _invoke(_args(tiny_routes, out, workers=2))  # the lock died with the process
    assert code == 0, text
    pd.testing.assert_frame_equal(_table(out), reference[1])
    assert all(c.problem is None and not c.adopt for c in _checks(out))
    assert not [p for p in (out / "steps").rglob(".*") if p.is_file()]  # no temporary file left


def test_truncated_chunk_is_refused_by_report_and_recomputed(tiny_routes, reference, copy):
    victim = _parts(copy)[5]
    data = victim.read_bytes()
    victim.write_bytes(data[: len(data) // 2])
    code, text = _invoke(["stats", "report", str(copy)])
    assert code == 2
    line = _one_line(text)
    assert "incomplete comparison" in line and f"{victim.stem} damaged (checksum)" in line
    mtimes = {p: p.stat().st_mtime_ns for p in _parts(copy) if p != victim}
    code, text = _invoke(_args(tiny_routes, copy))
    assert code == 0, text
    assert f"{victim}: damaged (checksum); recomputing it" in text
    assert "wrote 1 chunk(s)" in text
    assert all(p.stat().st_mtime_ns == m for p, m in mtimes.items())  # only the bad chunk ran again
    pd.testing.assert_frame_equal(_table(copy), reference[1])


@pytest.mark.parametrize("with_record", [False, True])
def test_duplicated_chunk_is_detected(tiny_routes, reference, copy, with_record):
    """part-00000 copied over part-00001: a valid parquet file, but the wrong one."""
    first, second = _parts(copy)[:2]
    shutil.copyfile(first, second)
    if with_record:  # the record too: checksum fine, route ids wrong
        shutil.copyfile(record_path(first), record_path(second))
        why = "wrong routes"
    else:
        why = "checksum"
    code, text = _invoke(["stats", "report", str(copy)])
    assert code == 2 and f"{second.stem} damaged ({why})" in _one_line(text)
    code, text = _invoke(_args(tiny_routes, copy))
    assert code == 0 and f"damaged ({why}); recomputing it" in text, text
    pd.testing.assert_frame_equal(_table(copy), reference[1])


def test_old_chunks_without_records_are_adopted_not_recomputed(tiny_routes, reference, copy):
    records = {p: record_path(p).read_text() for p in _parts(copy)}
    for p in records:
        record_path(p).unlink()  # as written by a version before chunk records
    first, second = _parts(copy)[:2]
    shutil.copyfile(first, second)  # ... and one of them overwritten by another chunk
    mtimes = {p: p.stat().st_mtime_ns for p in _parts(copy)}
    code, text = _invoke(_args(tiny_routes, copy))
    assert code == 0, text
    assert f"{second}: damaged (wrong routes); recomputing it" in text
    assert f"adopted {N_CHUNKS - 1} chunk(s)" in text and "wrote 1 chunk(s)" in text
    assert all(p.stat().st_mtime_ns == m for p, m in mtimes.items() if p != second)
    del records[second]  # recomputed: its measured select_time_s, hence its checksum, differ
    assert {p: record_path(p).read_text() for p in records} == records  # the same records as written
    pd.testing.assert_frame_equal(_table(copy), reference[1])


def test_deleted_chunk_report_refuses_and_allow_incomplete_says_so(reference, copy):
    victim = next(p for p in _parts(copy) if "selector=random" in str(p) and p.stem == "part-00003")
    victim.unlink()
    code, text = _invoke(["stats", "report", str(copy)])
    assert code == 2
    assert _one_line(text) == (f"Error: {copy}: incomplete comparison: layout=nominal selector=random "
                               "chunk 3 missing")
    code, text = _invoke(["stats", "report", str(copy), "--allow-incomplete"])
    assert code == 0, text
    md = (copy / "report" / "report.md").read_text().splitlines()
    assert "INCOMPLETE COMPARISON" in md[2] and "selector=random chunk 3 missing" in md[2]
    manifest = json.loads((copy / "report" / "manifest.json").read_text())
    assert manifest["incomplete"] == "layout=nominal selector=random chunk 3 missing"
    assert manifest["config"]["allow_incomplete"] is True


def test_unreadable_step_logs_are_one_line(copy):
    (copy / "manifest.json").unlink()  # no manifest: the files are read as they are
    bad = _parts(copy)[0]
    bad.write_bytes(b"not parquet at all")
    code, text = _invoke(["stats", "flops", str(copy)])
    assert code == 2 and f"{bad}: not a readable parquet file" in _one_line(text)
    import pyarrow as pa
    import pyarrow.parquet as pq

    pq.write_table(pa.table({"route_id": [1, 2]}), bad)  # readable, but not a step log
    code, text = _invoke(["stats", "report", str(copy)])
    assert code == 2 and f"{bad}: not a step log of this version" in _one_line(text)


# ----------------------------------------------------------------------------- locks
def test_a_second_process_is_refused(tiny_routes, reference, copy, tmp_path):
    with folder_lock(copy):
        code, text = _invoke(_args(tiny_routes, copy, selectors="myopic"))
        assert code == 2
        assert _one_line(text) == (f"Error: {copy} is in use by another marinabench process (pid {os.getpid()}); "
                                   "wait for it or use another --out")
        run = tmp_path / "run"
        with folder_lock(run):
            code, text = _invoke(["train", "--layout", "nominal", "--routes", str(tiny_routes), "--config", "quick",
                                  "--out", str(run), "--quiet"])
            assert code == 2 and "in use by another marinabench process" in _one_line(text)
    selectors = json.loads((copy / "manifest.json").read_text())["config"]["selectors"]
    assert "myopic" not in [s["name"] for s in selectors]  # the refused run changed nothing
    code, text = _invoke(_args(tiny_routes, copy))  # released: works again
    assert code == 0 and "already done" in text


def test_refused_compare_leaves_no_folder(tmp_path):
    code, text = _invoke(_args(tmp_path / "nowhere", tmp_path / "o"))
    assert code == 2 and "no manifest.json" in _one_line(text)
    assert not (tmp_path / "o").exists()


# ----------------------------------------------------------------------------- Ctrl-C
@pytest.mark.parametrize("second_sigint", [False, True])
def test_sigint_stops_compare_quickly_and_keeps_finished_chunks(tiny_routes, tmp_path, second_sigint):
    out = tmp_path / "int"
    proc = _spawn(_args(tiny_routes, out, selectors=SLOW, workers=2))
    try:
        _wait_for_parts(proc, out, 2)
        proc.send_signal(signal.SIGINT)
        sent = time.monotonic()
        if second_sigint:
            time.sleep(0.2)
            proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=15)  # never hangs CI
        elapsed = time.monotonic() - sent
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 130, err
    assert elapsed < 8
    line = _one_line(err)
    n_kept = len(_parts(out))
    assert line == (f"interrupted: {n_kept}/{N_CHUNKS} chunks done, kept in {out}; "
                    "rerun the same command to resume")
    assert 2 <= n_kept < N_CHUNKS
    checks = [c for c in _checks(out) if c.path.exists()]
    assert len(checks) == n_kept and all(c.problem is None for c in checks)
    assert not [p for p in (out / "steps").rglob(".*") if p.is_file()]  # no half-written chunk
    time.sleep(0.5)  # the workers are gone: nothing is written after the exit
    assert len(_parts(out)) == n_kept


def test_sigterm_stops_compare_and_its_workers_like_ctrl_c(tiny_routes, tmp_path):
    """SIGTERM (kill, a job scheduler) used to end compare with 143 and no word, its worker
    processes left running and writing; now it stops as Ctrl-C does: one line, exit 143, the
    finished chunks kept and verified, and nothing written after the exit."""
    out = tmp_path / "term"
    proc = _spawn(_args(tiny_routes, out, selectors=SLOW, workers=2))
    try:
        _wait_for_parts(proc, out, 2)
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=15)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 143, err
    n_kept = len(_parts(out))
    assert _one_line(err) == (f"interrupted: {n_kept}/{N_CHUNKS} chunks done, kept in {out}; "
                              "rerun the same command to resume")
    assert all(c.problem is None for c in _checks(out) if c.path.exists())
    time.sleep(2.0)  # workers still alive would go on finishing chunks
    assert len(_parts(out)) == n_kept
    assert not [p for p in (out / "steps").rglob(".*") if p.is_file()]


def test_sigint_during_gen_routes_leaves_no_folder(tmp_path):
    out = tmp_path / "routes"
    proc = _spawn(["gen-routes", "--layout", "nominal", "--train", "3000", "--val", "0", "--test", "0",
                   "--workers", "2", "--out", str(out), "--quiet"])
    try:
        deadline = time.monotonic() + 120.0  # a loaded machine can take long to import the command
        while not any(tmp_path.iterdir()) and time.monotonic() < deadline:  # its staging folder: work began
            time.sleep(0.2)
        time.sleep(0.5)
        assert proc.poll() is None
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 130
    assert _one_line(err) == f"interrupted: nothing written to {out}"
    assert list(tmp_path.iterdir()) == []  # neither the folder nor its staging copy


def test_ctrl_c_during_train_saves_a_resumable_checkpoint(tiny_routes, tmp_path, monkeypatch):
    from stable_baselines3.common.callbacks import BaseCallback

    import marinabench.training.train as tr

    cfg = tmp_path / "tiny.yaml"
    cfg.write_text("total_timesteps: 400\nn_envs: 2\nn_steps: 100\nbatch_size: 100\nn_epochs: 1\n"
                   "eval_every_steps: 200\neval_routes: 1\n")

    class CtrlC(BaseCallback):  # Ctrl-C in the middle of the second rollout
        def _on_step(self) -> bool:
            if self.model.num_timesteps >= 250:
                raise KeyboardInterrupt
            return True

    real = tr.make_callbacks
    monkeypatch.setattr(tr, "make_callbacks", lambda *a: [CtrlC(), *real(*a)])
    run = tmp_path / "run"
    args = ["train", "--layout", "nominal", "--routes", str(tiny_routes), "--config", str(cfg), "--out", str(run),
            "--quiet"]
    code, text = _invoke(args)
    assert code == 130
    assert _one_line(text) == (f"interrupted at 250 steps; checkpoint at 200 steps (the last update) saved to "
                               f"{run}/last_model.zip; rerun the same command with --resume to continue")
    monkeypatch.setattr(tr, "make_callbacks", real)
    code, text = _invoke(args + ["--resume"])
    assert code == 0 and "trained 400 steps" in text, text


# ----------------------------------------------------------------------------- permissions
def _make_read_only(folder: Path):
    """chmod for a user; ``chattr +i`` for root (root ignores permission bits). Returns an undo."""
    if os.geteuid() != 0:
        folder.chmod(0o555)
        return lambda: folder.chmod(0o755)
    if shutil.which("chattr") is None or subprocess.run(["chattr", "+i", str(folder)]).returncode != 0:
        pytest.skip("running as root without chattr: cannot make a folder read-only")
    return lambda: subprocess.run(["chattr", "-i", str(folder)], check=True)


@pytest.mark.parametrize("fresh", [True, False])
def test_read_only_output_folder_is_one_line(tiny_routes, copy, tmp_path, fresh):
    out = tmp_path / "ro" if fresh else copy
    out.mkdir(exist_ok=True)
    undo = _make_read_only(out)
    try:
        code, text = _invoke(_args(tiny_routes, out, selectors="myopic"))
    finally:
        undo()
    assert code == 2
    line = _one_line(text)
    assert str(out) in line and ("permitted" in line.lower() or "denied" in line.lower())


def test_folder_in_use_error_survives_another_process(tmp_path):
    """`train --workers` reports a seed process's error in the parent: the pickled error keeps its message
    (it was rebuilt from its one-string args: 'pid ' empty and 'use another in use')."""
    import pickle

    from marinabench.core.io import FolderInUseError

    err = pickle.loads(pickle.dumps(FolderInUseError(tmp_path / "seed-4", "20554", "--out")))
    assert isinstance(err, FolderInUseError)
    assert str(err) == (f"{tmp_path / 'seed-4'} is in use by another marinabench process (pid 20554); "
                        "wait for it or use another --out")
