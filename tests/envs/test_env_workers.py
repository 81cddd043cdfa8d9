"""MarinaWorkerVecEnv: bit-identical to MarinaVecEnv, uneven splits, errors, close, exit and Ctrl-C."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

from marinabench.envs.marina import EnvWorkerError, MarinaVecEnv, MarinaWorkerVecEnv


@pytest.fixture(scope="module")
def env_kwargs(tiny_routes):
    return {"layout": "nominal", "routes": str(tiny_routes), "split": "train"}


def _assert_same_steps(ref: MarinaVecEnv, env: MarinaWorkerVecEnv, steps: int, seed: int = 0) -> int:
    """Step both with the same random actions; every output bit-identical. Returns the episodes ended."""
    g = np.random.default_rng(seed)
    ended = 0
    for _ in range(steps):
        act = g.integers(0, ref.action_space.n, ref.num_envs)
        a, b = ref.step(act), env.step(act)
        for x, y in zip(a[:3], b[:3]):  # obs, rewards, dones
            assert x.dtype == y.dtype and x.shape == y.shape
            np.testing.assert_array_equal(x, y)
        assert len(a[3]) == len(b[3]) == ref.num_envs
        for ia, ib in zip(a[3], b[3]):
            assert ia.keys() == ib.keys()
            if "terminal_observation" in ia:
                np.testing.assert_array_equal(ia["terminal_observation"], ib["terminal_observation"])
                assert ia["TimeLimit.truncated"] is ib["TimeLimit.truncated"] is False
        ended += int(a[2].sum())
    return ended


def _pair(n_envs: int, n_workers: int, seed: int, env_kwargs):
    ref = MarinaVecEnv(n_envs, **env_kwargs)
    env = MarinaWorkerVecEnv(n_envs, n_workers=n_workers, **env_kwargs)
    for e in (ref, env):
        e.seed(seed)
    np.testing.assert_array_equal(ref.reset(), env.reset())
    return ref, env


def _gone(pid: int, wait_s: float = 10.0) -> bool:
    """The process ``pid`` has ended (absent or a zombie) within ``wait_s``."""
    deadline = time.monotonic() + wait_s
    while time.monotonic() < deadline:
        try:
            with open(f"/proc/{pid}/stat") as fh:
                if fh.read().rsplit(")", 1)[1].split()[0] == "Z":
                    return True
        except FileNotFoundError:
            return True
        time.sleep(0.1)
    return False


def test_two_workers_match_in_process_vec_env(env_kwargs):
    ref, env = _pair(4, 2, 100, env_kwargs)
    try:
        assert list(env.bounds) == [0, 2, 4]
        assert env.observation_space == ref.observation_space and env.action_space == ref.action_space
        ended = _assert_same_steps(ref, env, 900)
        assert ended >= 4  # several episodes ended and auto-reset
        # a second reset with new seeds and per-env options reaches the right slots
        for e in (ref, env):
            e.seed(7)
            e.set_options([{}, {"episode_seed": 3}, {}, {"episode_seed": 5}])
        np.testing.assert_array_equal(ref.reset(), env.reset())
        _assert_same_steps(ref, env, 200, seed=1)
    finally:
        env.close()


def test_uneven_split_and_attributes(env_kwargs):
    ref, env = _pair(5, 2, 3, env_kwargs)
    try:
        assert list(env.bounds) == [0, 3, 5]
        assert _assert_same_steps(ref, env, 300) >= 1
        assert env.get_attr("num_envs") == [3, 3, 3, 2, 2]  # each slot's worker env
        assert env.get_attr("num_envs", indices=[4, 0]) == [2, 3]
        env.set_attr("marker", 1, indices=[4])
        assert env.get_attr("marker", indices=4) == [1]
        assert not env.has_attr("marker")  # worker 0 has none: AttributeError in the parent
        assert env.env_is_wrapped(object) == [False] * 5
        _assert_same_steps(ref, env, 20)  # attribute errors leave the env usable
    finally:
        env.close()


def test_one_worker_and_close(env_kwargs):
    ref, env = _pair(2, 1, 9, env_kwargs)
    procs = list(env._procs)
    _assert_same_steps(ref, env, 50)
    env.close()
    env.close()  # idempotent
    assert all(not p.is_alive() and p.exitcode == 0 for p in procs)  # ended on "close", not killed
    with pytest.raises(EnvWorkerError, match="closed"):
        env.step(np.zeros(2, int))


def test_worker_busy_time_counts_steps_and_resets(env_kwargs):
    env = MarinaWorkerVecEnv(3, n_workers=2, **env_kwargs)
    try:
        env.seed(0)
        env.reset()
        env.worker_busy_s()  # reset after the warm-up and the reset
        start = time.perf_counter()
        for a in range(7):
            env.step(np.full(3, a % env.action_space.n))
        wall_s = time.perf_counter() - start
        busy = env.worker_busy_s()
        assert [n for _, n in busy] == [7, 7]  # one count per vec-step in each worker
        assert all(0.0 < s <= wall_s for s, _ in busy)  # a worker's own time is inside the parent's wall
        assert env.worker_busy_s() == [(0.0, 0), (0.0, 0)]  # reset by the read
    finally:
        env.close()


def test_bad_worker_count(env_kwargs):
    with pytest.raises(ValueError, match="n_workers"):
        MarinaWorkerVecEnv(2, n_workers=3, **env_kwargs)
    with pytest.raises(ValueError, match="n_workers"):
        MarinaWorkerVecEnv(2, n_workers=0, **env_kwargs)


def test_worker_exception_is_raised_in_the_parent(env_kwargs):
    env = MarinaWorkerVecEnv(3, n_workers=2, **env_kwargs)
    env.seed(0)
    env.reset()
    start = time.perf_counter()
    with pytest.raises(IndexError) as err:
        env.step(np.array([0, 1, 99]))  # slot 2 (worker 1) gets an action out of range
    assert time.perf_counter() - start < 30  # raised, not a hang
    note = "\n".join(err.value.__notes__)
    assert "worker 1 (envs 2-2) during step" in note and "Traceback" in note and "step_wait" in note
    assert all(not p.is_alive() for p in env._procs)  # the env closed itself
    with pytest.raises(EnvWorkerError, match="closed"):
        env.reset()


def test_worker_death_is_raised_in_the_parent(env_kwargs):
    env = MarinaWorkerVecEnv(2, n_workers=2, **env_kwargs)
    env.seed(0)
    env.reset()
    env._procs[1].kill()
    env._procs[1].join(5)
    with pytest.raises(EnvWorkerError, match=r"worker 1 \(envs 1-1\) exited unexpectedly during step \(exit code -9\)"):
        env.step(np.zeros(2, int))
    assert all(not p.is_alive() for p in env._procs)


def test_a_bad_env_argument_is_raised_at_construction(tmp_path):
    with pytest.raises(Exception) as err:
        MarinaWorkerVecEnv(2, n_workers=2, routes=str(tmp_path / "missing"))
    assert any("during start" in n for n in err.value.__notes__)


_SCRIPT = """
import sys
import numpy as np
from marinabench.envs.marina import MarinaWorkerVecEnv

if __name__ == "__main__":
    idle = MarinaWorkerVecEnv(2, n_workers=2, routes={routes!r})  # never closed: must end at exit
    env = MarinaWorkerVecEnv(2, n_workers=2, routes={routes!r})  # stepping when Ctrl-C comes
    env.seed(0)
    env.reset()
    print(*[p.pid for e in (idle, env) for p in e._procs], flush=True)
    try:
        while True:
            env.step(np.zeros(2, int))
    except KeyboardInterrupt:
        print("interrupted", flush=True)
"""


def test_workers_end_on_ctrl_c_and_at_interpreter_exit(tiny_routes, tmp_path):
    script = tmp_path / "run_env.py"
    script.write_text(textwrap.dedent(_SCRIPT.format(routes=str(tiny_routes))))
    env = {**os.environ, "PYTHONPATH": os.getcwd()}
    proc = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=env, start_new_session=True)
    pids = [int(p) for p in proc.stdout.readline().split()]
    assert len(pids) == 4, proc.stderr.read()
    time.sleep(0.5)
    os.killpg(proc.pid, signal.SIGINT)  # as a terminal's Ctrl-C does: the parent, its workers, the fork server
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 0, err
    assert out.strip() == "interrupted"
    assert err.strip() == ""  # no traceback from the parent, a worker or the fork server
    assert all(_gone(pid) for pid in pids)


def test_train_config_env_workers():
    import dataclasses

    from marinabench.core.settings import FieldError
    from marinabench.training.config import TrainConfig
    from marinabench.training.ppo import make_training_env

    assert TrainConfig().env_workers == 1
    for bad in (0, 51):
        with pytest.raises(FieldError) as err:
            dataclasses.replace(TrainConfig(), env_workers=bad).validate()
        assert err.value.field_name == "env_workers"
    cfg = dataclasses.replace(TrainConfig(), n_envs=2)
    assert type(make_training_env(cfg, "nominal", "routes/nominal")) is MarinaVecEnv


def test_env_workers_train_the_same_policy(tiny_routes):
    """End to end: PPO on 2 workers trains the bit-identical policy of the in-process env."""
    from marinabench.bench.train import bench_train, format_profile

    runs = {w: bench_train(routes=str(tiny_routes), n_envs=4, n_steps=32, rollouts=1, torch_threads=1, env_workers=w)
            for w in (1, 2)}
    assert runs[2]["cfg"].env_workers == 2
    assert runs[1]["median"]["policy_digest"] == runs[2]["median"]["policy_digest"]
    out = format_profile(runs[2])
    assert "simulation in 2 worker process(es)" in out and "simulation split (seconds)" not in out
    assert runs[2]["median"]["workers_cpu_s"] > 0

