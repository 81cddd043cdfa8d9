"""MarinaEnv's render modes (rgb_array, human) and the frames of marinabench.envs.render."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

import marinabench.envs.render as render
from marinabench.envs.marina import ENV_ID, MarinaEnv


@pytest.fixture(scope="module")
def env_kwargs(tiny_routes):
    return {"layout": "nominal", "routes": str(tiny_routes), "split": "train"}


def test_rgb_array_frames(env_kwargs):
    env = MarinaEnv(**env_kwargs, render_mode="rgb_array", render_width_px=320)
    assert env.metadata["render_modes"] == ["rgb_array", "human"] and env.metadata["render_fps"] > 0
    env.reset(seed=0)
    first = env.render()
    assert first.dtype == np.uint8 and first.ndim == 3 and first.shape[1] == 320 and first.shape[2] == 3
    assert len(np.unique(first.reshape(-1, 3), axis=0)) > 20  # a picture, not a blank canvas
    frames = []
    for a in (0, 3, 0, 3):  # a camera, then a LiDAR: the highlighted coverage changes
        env.step(a)
        frames.append(env.render())
    assert all(f.shape == first.shape for f in frames)
    assert not np.array_equal(frames[0], frames[1])
    assert env.render() is not frames[-1] and np.array_equal(env.render(), frames[-1])  # a fresh array, same frame
    env.close()


def test_rendering_leaves_the_episode_unchanged(env_kwargs):
    def run(mode):
        env = MarinaEnv(**env_kwargs, render_mode=mode, render_width_px=240)
        obs, _ = env.reset(seed=3)
        out = [obs]
        for k in range(25):
            obs, r, term, _, _ = env.step(k % 5)
            out += [obs, np.array([r, term])]
            if mode:
                env.render()
            if term:
                break
        return np.concatenate([np.ravel(o) for o in out])

    assert np.array_equal(run(None), run("rgb_array"))


def test_no_rendering_work_when_off(env_kwargs, monkeypatch):
    """render_mode=None: no trace is recorded, no renderer built, nothing drawn, step after step."""
    calls = []

    def spy(name):
        def fail(*args, **kwargs):
            calls.append(name)
            raise AssertionError(f"{name} called with render_mode=None")
        return fail

    for name in ("EnvView.__init__", "EnvView.add", "EpisodeTrace.add", "Renderer.__init__", "Renderer.draw"):
        cls, meth = name.split(".")
        monkeypatch.setattr(getattr(render, cls), meth, spy(name))
    env = MarinaEnv(**env_kwargs)
    env.reset(seed=0)
    for k in range(40):
        if env.step(k % 5)[2]:
            env.reset()
    assert calls == [] and env._view is None
    with pytest.warns(UserWarning, match="render_mode"):
        assert env.render() is None


def test_render_mode_checks(env_kwargs):
    import gymnasium as gym

    with pytest.raises(ValueError, match="render_mode"):
        MarinaEnv(**env_kwargs, render_mode="ansi")
    env = MarinaEnv(**env_kwargs, render_mode="rgb_array")
    with pytest.raises(gym.error.ResetNeeded):
        env.render()


def test_human_mode_headless(env_kwargs):
    """On the Agg backend 'human' draws, warns once that nothing is shown, and returns None."""
    import matplotlib

    assert matplotlib.get_backend().lower() == "agg"
    env = MarinaEnv(**env_kwargs, render_mode="human", render_width_px=240)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        env.reset(seed=0)
        env.step(0)
        assert env.render() is None
    assert sum("not shown" in str(w.message) for w in caught) == 1
    env.close()


def test_env_checkers_with_rendering(env_kwargs):
    """Gymnasium's check_env with its render checks (every declared mode, via the env's spec) and
    SB3's check_env with its render check."""
    import gymnasium as gym
    from gymnasium.utils.env_checker import check_env as gym_check
    from stable_baselines3.common.env_checker import check_env as sb3_check

    kwargs = {**env_kwargs, "render_width_px": 200}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        env = gym.make(ENV_ID, render_mode="rgb_array", **kwargs)
        gym_check(env.unwrapped, skip_render_check=False)
        sb3_check(MarinaEnv(**kwargs, render_mode="rgb_array"), warn=False, skip_render_check=False)
        sb3_check(MarinaEnv(**kwargs, render_mode="human"), warn=False, skip_render_check=False)
        env.close()


def test_trace_keeps_only_the_latest_cloud_in_the_env(env_kwargs):
    env = MarinaEnv(**env_kwargs, render_mode="rgb_array", render_width_px=200)
    env.reset(seed=1)
    for k in range(60):
        if env.step(k % 5)[2]:
            break
    frames = env._view.trace.frames
    assert frames[-1].cloud is not None and frames[-1].cloud.shape[1] == 2
    assert sum(f.cloud is not None for f in frames) == 1
    ts = [f.t_s for f in frames]
    assert ts == sorted(ts) and len(set(ts)) == len(ts)  # one frame per step, bootstrap steps included


def test_ellipse_params():
    w, h, a = render.ellipse_params(np.diag([16.0, 1.0]), sigma=2.0)
    assert (w, h) == pytest.approx((16.0, 4.0)) and abs(math.sin(math.radians(a))) < 1e-9
    w, h, a = render.ellipse_params(np.array([[1.0, 0.0], [0.0, 9.0]]), sigma=1.0)
    assert (w, h) == pytest.approx((6.0, 2.0)) and abs(math.cos(math.radians(a))) < 1e-9
