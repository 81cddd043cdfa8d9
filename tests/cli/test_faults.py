"""Fault injection on tiny comparisons and trainings: killed runs and their workers, damaged chunks,
chunks of another run, locks, Ctrl-C and SIGTERM, read-only folders, bad values, damaged training files,
failing plug-ins, a killed training resumed.

Each comparison case works on a copy of one small reference comparison (12 routes x 2 selectors, one
route per chunk) and checks the exit code, that the message is one line without a traceback, and that
the rows after recovery equal the uninterrupted reference.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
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


@pytest.mark.parametrize("stop, code", [(signal.SIGTERM, 143), (signal.SIGHUP, 129)], ids=["SIGTERM", "SIGHUP"])
def test_a_stop_signal_stops_compare_and_its_workers_like_ctrl_c(tiny_routes, tmp_path, stop, code):
    """SIGTERM (kill, a job scheduler) used to end compare with 143 and no word, its worker
    processes left running and writing; SIGHUP (a closed terminal) killed it without cleanup. Both
    now stop it as Ctrl-C does: one line, exit 128 + the signal, the finished chunks kept and
    verified, and nothing written after the exit."""
    out = tmp_path / "term"
    proc = _spawn(_args(tiny_routes, out, selectors=SLOW, workers=2))
    try:
        _wait_for_parts(proc, out, 2)
        proc.send_signal(stop)
        _, err = proc.communicate(timeout=15)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == code, err
    n_kept = len(_parts(out))
    assert _one_line(err) == (f"interrupted: {n_kept}/{N_CHUNKS} chunks done, kept in {out}; "
                              "rerun the same command to resume")
    assert all(c.problem is None for c in _checks(out) if c.path.exists())
    time.sleep(2.0)  # workers still alive would go on finishing chunks
    assert len(_parts(out)) == n_kept
    assert not [p for p in (out / "steps").rglob(".*") if p.is_file()]


def _descendants(pid: int) -> set[int]:
    """Every live process below ``pid`` (from /proc; zombies waiting to be reaped do not count)."""
    parents: dict[int, int] = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:  # ended meanwhile
            continue
        if fields[0] != "Z":
            parents[int(stat.parent.name)] = int(fields[1])
    out, todo = set(), [pid]
    while todo:
        p = todo.pop()
        kids = {c for c, pp in parents.items() if pp == p}
        todo.extend(kids - out)
        out |= kids
    return out


def _alive(pids: set[int]) -> set[int]:
    alive = set()
    for p in pids:
        try:
            state = Path(f"/proc/{p}/stat").read_text().rsplit(")", 1)[1].split()[0]
        except OSError:
            continue
        if state != "Z":
            alive.add(p)
    return alive


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="lists processes through /proc")
@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGTERM])
def test_workers_die_with_their_parent(tiny_routes, tmp_path, sig):
    """A killed compare leaves no worker behind, SIGKILL included (no handler runs: the workers end
    through the parent-death signal, core.procs.die_with_parent). Workers that outlived it used to go
    on writing their queued chunks, into a folder that another run may own by then."""
    out = tmp_path / "orphans"
    proc = _spawn(_args(tiny_routes, out, selectors=SLOW, workers=2), start_new_session=True)
    try:
        _wait_for_parts(proc, out, 1)
        workers = _descendants(proc.pid)
        assert len(workers) >= 2, workers
        proc.send_signal(sig)
        proc.wait(timeout=15)  # not communicate(): a live worker holds its stdout and stderr open
        deadline = time.monotonic() + 5.0
        while _alive(workers) and time.monotonic() < deadline:
            time.sleep(0.1)
        left = _alive(workers)
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)  # never leave them to the next test
        proc.communicate(timeout=15)
    assert not left, f"worker processes {sorted(left)} outlived compare ({signal.Signals(sig).name})"
    n_kept = len(_parts(out))
    time.sleep(1.0)
    assert len(_parts(out)) == n_kept  # nothing written after the parent died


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
    assert "resumed from resume point at 200 steps (bit-identical)" in text, text
    whole = tmp_path / "whole"  # the same run, never stopped
    code, text = _invoke(args[:-3] + ["--out", str(whole), "--quiet"])
    assert code == 0, text
    logs = [pd.read_csv(r / "eval_log.csv").drop(columns="eval_wall_s") for r in (whole, run)]
    pd.testing.assert_frame_equal(logs[0], logs[1])
    _assert_same_weights(_weights(whole), _weights(run))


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


# ----------------------------------------------------------------------------- run identity
def _settings(routes, seed, eig_draws=4, selectors="always-on"):
    from marinabench.evaluation.rollout import ComparisonSettings
    from marinabench.selection.selectors import SelectorSpec

    return ComparisonSettings(["nominal"], str(routes), "train", 2, SelectorSpec.parse_list(selectors), seed,
                              eig_draws=eig_draws, chunk_size=1)


def test_an_orphaned_writer_of_a_replaced_run_is_refused_on_write_and_on_read(tiny_routes, tmp_path):
    """The orphan scenario, in one process: run A (seed 0) plans its chunks; the folder is started again as run
    B (seed 1, --overwrite) while a writer of A still has a chunk to finish. It used to rename A's chunk into B's
    folder, where resume called it done and the report read seed-0 rows under a seed-1 manifest. Now the writer
    reads the folder's run identity again right before the rename and writes nothing; a chunk of A that got in
    anyway (the check and the rename are not one step) is named by the report and recomputed by the resume."""
    from marinabench.evaluation.rollout import plan_comparison, run_task
    from marinabench.evaluation.step_log import ChunkRefused, write_chunk

    out = tmp_path / "cmp"
    tasks_a, _ = plan_comparison(out, _settings(tiny_routes, seed=0))
    args = ["compare", "--layout", "nominal", "--routes", str(tiny_routes), "--split", "train", "--n-routes", "2",
            "--selectors", "always-on", "--chunk-size", "1", "--seed", "1", "--workers", "1", "--out", str(out),
            "--overwrite", "--quiet"]
    code, text = _invoke(args)
    assert code == 0, text
    b_rows = _table(out)
    part = Path(tasks_a[1].out_file)
    part.unlink()  # B's chunk 1 gone: A's writer now finishes its chunk 1
    with pytest.raises(ChunkRefused, match=f"{part}: not written: the folder now holds another run"):
        run_task(tasks_a[1])
    assert not part.exists() and not list(part.parent.glob(".*.tmp"))
    # the read side: A's chunk as the race would have left it (written before B's manifest was in place)
    import dataclasses

    summary = run_task(dataclasses.replace(tasks_a[1], manifest_file=None))
    assert Path(summary["file"]) == part and part.exists()
    code, text = _invoke(["stats", "report", str(out)])
    assert code == 2
    line = _one_line(text)
    assert f"{part.stem} written by another run (run identity {tasks_a[1].identity}" in line
    code, text = _invoke(args[:-2] + ["--quiet"])  # resume B
    assert code == 0 and f"{part}: written by another run" in text and "recomputing it" in text, text
    pd.testing.assert_frame_equal(_table(out), b_rows)
    assert (_table(out)["seed"] == 1).all()
    with pytest.raises(ChunkRefused):  # also a writer whose manifest is gone or unreadable writes nothing
        (out / "manifest.json").write_text("{")
        write_chunk(part, read_steps(out, files=[part]).drop(["layout", "selector"]), identity="0" * 16,
                    manifest_file=out / "manifest.json", layout="nominal", selector="always-on")


def test_a_folder_begun_before_run_identities_still_reads_and_resumes(tiny_routes, reference, copy):
    """Chunks without an identity (records and files written before chunks carried one) in a folder whose
    manifest predates identities: read and resumed as before."""
    import pyarrow.parquet as pq

    from marinabench.evaluation.step_log import IDENTITY_METADATA_KEY

    manifest = json.loads((copy / "manifest.json").read_text())
    del manifest["config"]["run_identity"]
    (copy / "manifest.json").write_text(json.dumps(manifest))
    for part in _parts(copy):
        table = pq.read_table(part)
        meta = {k: v for k, v in table.schema.metadata.items() if k != IDENTITY_METADATA_KEY}
        pq.write_table(table.replace_schema_metadata(meta), part, compression="zstd")
        record_path(part).unlink()  # re-adopted from the files (no identity in them either)
    code, text = _invoke(_args(tiny_routes, copy))
    assert code == 0 and f"adopted {N_CHUNKS} chunk(s)" in text, text
    code, text = _invoke(["stats", "report", str(copy)])
    assert code == 0, text
    assert "run_identity" not in json.loads((copy / "manifest.json").read_text())["config"]
    pd.testing.assert_frame_equal(_table(copy), reference[1])


# ----------------------------------------------------------------------------- values refused up front
@pytest.mark.parametrize("command, seed, limit", [("compare", "-1", 2**63 - 1), ("train", "-1", 2**32 - 1),
                                                  ("train", str(2**32), 2**32 - 1),
                                                  ("gen-routes", "-5", 2**63 - 1)])
def test_a_bad_seed_is_one_line_before_anything_is_written(tiny_routes, tmp_path, command, seed, limit):
    """--seed -1 used to end in a traceback (the keyed streams or numpy refused it) after a manifest or
    config.yaml was written."""
    out = tmp_path / "out"
    extra = {"compare": ["--routes", str(tiny_routes), "--selectors", "always-on", "--workers", "1"],
             "train": ["--routes", str(tiny_routes), "--config", "quick"],
             "gen-routes": ["--train", "2", "--val", "0", "--test", "0", "--workers", "1"]}[command]
    code, text = _invoke([command, "--layout", "nominal", *extra, "--seed", seed, "--out", str(out), "--quiet"])
    assert code == 2
    assert _one_line(text) == f"Error: --seed {seed}: a seed is an integer from 0 to {limit} " + (
        "(numpy's global generator is seeded with it)" if command == "train" else
        "(random streams are keyed by it and step logs store it as int64)")
    assert not out.exists()


def test_a_layout_with_more_sensors_than_the_step_log_holds_is_refused_by_layout_check(world, tiny_routes, tmp_path):
    """64 sensors passed `layout check`; compare then failed with a traceback ("at most 63 sensors")."""
    from marinabench.bench.scaling import synthetic_layout

    big = synthetic_layout(world, 64, 0, tmp_path)
    want = f"Error: {big}: sensors: 64 sensors; a layout has at most 63"
    code, text = _invoke(["layout", "check", "--layout", str(big)])
    assert code == 2 and _one_line(text).startswith(want), text
    out = tmp_path / "cmp"
    code, text = _invoke(["compare", "--layout", str(big), "--routes", str(tiny_routes), "--selectors", "always-on",
                          "--workers", "1", "--out", str(out), "--quiet"])
    assert code == 2 and _one_line(text).startswith(want), text
    assert not out.exists()
    code, text = _invoke(["layout", "check", "--layout", str(synthetic_layout(world, 63, 0, tmp_path))])
    assert code == 0, text


# ----------------------------------------------------------------------------- damaged training files
def _resumable_run(routes, run: Path) -> Path:
    """A run folder as `train --config quick` leaves it for --resume (its config.yaml and state.json, a
    last_model.zip that is never read: the checks refuse first)."""
    from marinabench.core.settings import to_mapping
    from marinabench.sim.simulation import SIM_VERSION
    from marinabench.training.checkpoints import run_config_bytes
    from marinabench.training.config import load_train_config

    run.mkdir()
    record = {"layout": "nominal", "routes": str(routes), "seed": 0, "sim_version": SIM_VERSION,
              "train": to_mapping(load_train_config("quick"))}
    (run / "config.yaml").write_bytes(run_config_bytes(record))
    (run / "state.json").write_text(json.dumps({"next_eval": 4000, "best_rmse_m": 30.0, "last_timesteps": 2000}))
    (run / "last_model.zip").write_bytes(b"")
    return run


def _resume(routes, run):
    return _invoke(["train", "--layout", "nominal", "--routes", str(routes), "--config", "quick", "--out", str(run),
                    "--resume", "--quiet"])


@pytest.mark.parametrize("name", ["state.json", "config.yaml"])
def test_a_truncated_training_file_is_named_as_damaged(tiny_routes, tmp_path, name):
    """A truncated state.json was a JSONDecodeError traceback; a truncated config.yaml read as "a different
    training config"."""
    run = _resumable_run(tiny_routes, tmp_path / "run")
    path = run / name
    data = path.read_bytes()
    path.write_bytes(data[: len(data) * 2 // 3])
    code, text = _resume(tiny_routes, run)
    assert code == 2
    line = _one_line(text)
    assert line.startswith(f"Error: {path}: damaged file (") and "different training config" not in line, line
    assert line.endswith("restore it, or start the run afresh with --overwrite"), line


def test_a_config_yaml_with_a_wrong_checksum_is_damaged_and_one_without_is_read(tiny_routes, tmp_path):
    run = _resumable_run(tiny_routes, tmp_path / "run")
    path = run / "config.yaml"
    good = path.read_text()
    path.write_text(good.replace("gamma: 0.995", "gamma: 0.99"))
    code, text = _resume(tiny_routes, run)
    assert code == 2 and "damaged file (its checksum does not match: truncated or edited)" in _one_line(text)
    path.write_text(good.replace("gamma: 0.995", "gamma: 0.99").rsplit("# sha256", 1)[0])  # a file of older runs
    code, text = _resume(tiny_routes, run)
    assert code == 2 and "different training config (gamma: 0.99 in the run, 0.995 here)" in _one_line(text)


# ----------------------------------------------------------------------------- plug-ins
def test_a_plugin_whose_predict_raises_is_one_line_and_the_folder_resumes(tiny_routes, tmp_path):
    plugin = tmp_path / "boom.py"
    plugin.write_text("class Boom:\n    def __init__(self, n_sensors):\n        self.n = n_sensors\n"
                      "    def predict(self, observation, state=None, episode_start=None, deterministic=True):\n"
                      "        return 1 // 0\n")
    out = tmp_path / "cmp"
    args = ["compare", "--layout", "nominal", "--routes", str(tiny_routes), "--split", "train", "--n-routes", "2",
            "--selectors", f"always-on,boom={plugin}:Boom", "--chunk-size", "1", "--workers", "1", "--out", str(out),
            "--quiet"]
    code, text = _invoke(args)
    assert code == 2
    assert _one_line(text) == (f"Error: plug-in selector 'boom' ({plugin}:Boom): failed on layout nominal, split "
                               "train, route 0: ZeroDivisionError: integer division or modulo by zero; the finished "
                               "chunks are kept: fix the plug-in and rerun the same command to resume")
    kept = {p: p.stat().st_mtime_ns for p in _parts(out)}
    assert len(kept) == 2 and all("always-on" in str(p) for p in kept)
    plugin.write_text(plugin.read_text().replace("return 1 // 0", "import numpy as np\n"
                                                 "        return np.zeros(len(observation), int), state"))
    proc = _spawn(args)  # a fresh process: this one has the plug-in's module loaded
    out_text, err_text = proc.communicate(timeout=300)
    assert proc.returncode == 0 and "wrote 2 chunk(s)" in out_text, out_text + err_text
    assert all(p.stat().st_mtime_ns == m for p, m in kept.items())


# ----------------------------------------------------------------------------- training resume
TINY_TRAINING = ("total_timesteps: 1000\nn_envs: 2\nn_steps: 100\nbatch_size: 100\nn_epochs: 2\n"
                 "eval_every_steps: 200\neval_routes: 1\n")


def _weights(run: Path) -> dict:
    from stable_baselines3 import PPO

    model = PPO.load(run / "last_model.zip", device="cpu")
    opt = model.policy.optimizer.state_dict()["state"]
    return {"policy": {k: v.numpy() for k, v in model.policy.state_dict().items()},
            "adam": {(i, k): v.numpy() for i, s in opt.items() for k, v in s.items()},
            "updates": model._n_updates, "steps": model.num_timesteps}


def _assert_same_weights(a: dict, b: dict) -> None:
    assert (a["updates"], a["steps"]) == (b["updates"], b["steps"])
    for part in ("policy", "adam"):
        assert a[part].keys() == b[part].keys()
        for k in a[part]:
            np.testing.assert_array_equal(a[part][k], b[part][k], err_msg=f"{part} {k}")


def test_a_killed_training_resumes_bit_identically(tiny_routes, tmp_path):
    """SIGKILL in the middle of a run, then --resume: the same evaluation log and the same final weights, Adam
    state and normaliser as a run never stopped. It used to continue from the last validation's checkpoint (the
    policy before that rollout's update, fresh env episodes, re-seeded generators): its log differed from the
    first validation after the kill on."""
    import pickle

    cfg = tmp_path / "tiny.yaml"
    cfg.write_text(TINY_TRAINING)

    def args(run):
        return ["train", "--layout", "nominal", "--routes", str(tiny_routes), "--config", str(cfg), "--out", str(run),
                "--quiet"]

    whole = _spawn(args(tmp_path / "whole"))
    killed = tmp_path / "killed"
    proc = _spawn(args(killed), start_new_session=True)
    try:
        start = time.monotonic()
        while not (killed / "eval_log.csv").exists() or len((killed / "eval_log.csv").read_text().splitlines()) < 3:
            assert proc.poll() is None, proc.communicate()
            assert time.monotonic() - start < 120, "no validation in time"
            time.sleep(0.02)
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate(timeout=30)
        assert whole.wait(timeout=300) == 0, whole.communicate()
    finally:
        for p in (proc, whole):
            if p.poll() is None:
                p.kill()
            p.communicate()
    assert (killed / "resume_point.pkl").exists() and not (killed / "state.json").read_text().count('"timesteps"')
    older = tmp_path / "older"  # the same folder as a version without resume points left it
    shutil.copytree(killed, older)
    (older / "resume_point.pkl").unlink()
    code, text = _invoke(args(killed) + ["--resume"])
    assert code == 0 and "trained 1000 steps" in text and "(bit-identical)" in text, text
    state = json.loads((killed / "state.json").read_text())
    assert state["resumed_from"].startswith("resume point at ") and state["resumed_from"].endswith("(bit-identical)")
    logs = [pd.read_csv(r / "eval_log.csv").drop(columns="eval_wall_s") for r in (tmp_path / "whole", killed)]
    pd.testing.assert_frame_equal(logs[0], logs[1])
    assert list(logs[1]["timesteps"]) == [200, 400, 600, 800, 1000]
    _assert_same_weights(_weights(tmp_path / "whole"), _weights(killed))
    norms = [pickle.loads((r / "last_model_vecnormalize.pkl").read_bytes()) for r in (tmp_path / "whole", killed)]
    for a in ("mean", "var"):
        np.testing.assert_array_equal(getattr(norms[0].obs_rms, a), getattr(norms[1].obs_rms, a))
        np.testing.assert_array_equal(getattr(norms[0].ret_rms, a), getattr(norms[1].ret_rms, a))
    assert not (killed / "resume_point.pkl").exists()  # a finished run keeps none
    # without a resume point: from last_model.zip, not bit-identical (training.checkpoints says what differs);
    # what holds: the log up to that checkpoint
    checkpoint = _weights(older)["steps"]
    code, text = _invoke(args(older) + ["--resume"])
    assert code == 0 and f"last_model.zip at {checkpoint} steps (not bit-identical: no resume point)" in text, text
    fallback = pd.read_csv(older / "eval_log.csv").drop(columns="eval_wall_s").set_index("timesteps")
    whole = logs[0].set_index("timesteps")
    before, after = fallback.index <= checkpoint, fallback.index > checkpoint
    pd.testing.assert_frame_equal(fallback[before], whole.loc[fallback.index[before]])
    assert after.any() and not fallback[after].equals(whole.loc[fallback.index[after]])
