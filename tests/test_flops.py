"""FLOP accounting: the actor against 2·Σ(in·out) + extras, EIG-SS and PF scaling, the table."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from marinabench import flops

N_SENSORS = 5
OBS = 11 + 9 * N_SENSORS  # 56


def _relu_policy():
    """An SB3 actor-critic policy like the paper's, with ReLU activations."""
    import gymnasium as gym
    import torch
    from stable_baselines3.common.policies import ActorCriticPolicy

    return ActorCriticPolicy(gym.spaces.Box(0.0, 1.0, (OBS,), np.float32),
                             gym.spaces.Discrete(N_SENSORS), lambda _: 3e-4,
                             net_arch={"pi": [128, 128], "vf": [128, 128]},
                             activation_fn=torch.nn.ReLU)


def _dummy_ppo():
    """An untrained SB3 PPO with the paper's architecture on a 56-d Box / Discrete(5) env."""
    import gymnasium as gym
    from stable_baselines3 import PPO

    class Dummy(gym.Env):
        observation_space = gym.spaces.Box(0.0, 1.0, (OBS,), np.float32)
        action_space = gym.spaces.Discrete(N_SENSORS)

        def reset(self, *, seed=None, options=None):
            return np.zeros(OBS, np.float32), {}

        def step(self, action):
            return np.zeros(OBS, np.float32), 0.0, True, False, {}

    return PPO("MlpPolicy", Dummy(), seed=0, device="cpu",
               policy_kwargs={"net_arch": {"pi": [128, 128], "vf": [128, 128]}})


def test_actor_flops_equal_dense_count_plus_listed_extras():
    layers = [(OBS, 128), (128, 128), (128, N_SENSORS)]
    matmul = 2 * sum(i * o for i, o in layers)
    assert matmul == 2 * (56 * 128 + 128 * 128 + 128 * 5)
    bias = 128 + 128 + 5
    tanh = flops.TANH_FLOPS * (128 + 128)
    norm = flops.NORMALISATION_FLOPS_PER_INPUT * 56
    argmax = N_SENSORS - 1
    p = flops.policy_flops(N_SENSORS)
    assert p.layers == tuple(layers)
    assert p.matmul == matmul  # FlopCounterMode: 2 FLOPs per multiply-add, critic not run
    assert (p.bias, p.activation, p.normalisation, p.argmax) == (bias, tanh, norm, argmax)
    assert p.total == matmul + bias + tanh + norm + argmax
    assert sum(i.flops for i in p.items()) == p.total
    # the documented constants: tanh via exp, normalisation (x - mu) * (1/sigma) clipped
    assert flops.TANH_FLOPS == 5 and flops.NORMALISATION_FLOPS_PER_INPUT == 4


def test_actor_flops_of_a_saved_model_and_other_widths(tmp_path):
    model = _dummy_ppo()
    model.save(tmp_path / "ppo.zip")
    built = flops.policy_flops(N_SENSORS)
    assert flops.policy_flops(N_SENSORS, model=model).total == built.total
    assert flops.policy_flops(N_SENSORS, model=tmp_path / "ppo.zip").total == built.total
    relu = flops.policy_flops(N_SENSORS, model=_relu_policy())
    assert relu.activation == 256 and relu.activation_name == "ReLU"
    small = flops.policy_flops(3, hidden=(64,))
    assert small.matmul == 2 * (38 * 64 + 64 * 3)
    assert small.total == small.matmul + (64 + 3) + 5 * 64 + 4 * 38 + 2
    with pytest.raises(ValueError, match="actions"):
        flops.policy_flops(4, model=model)


def test_eig_flops_linear_in_sensors_and_draws():
    P = 500
    f = flops.eig_flops
    per_sensor = {f(n + 1, P, 4) - f(n, P, 4) for n in range(1, 8)}
    assert len(per_sensor) == 1  # exactly the same increment per candidate sensor
    per_draw = {f(5, P, m + 1) - f(5, P, m) for m in range(1, 8)}
    assert len(per_draw) == 1
    (d_draw,) = per_draw
    assert d_draw == 5 * (f(1, P, 2) - f(1, P, 1))  # one more draw per candidate: N-fold
    # a draw: measurement covariance, particle draw, noise, a simulated detection update with
    # fresh moments for the gate, its entropy, its IG and share of the mean (camera candidates)
    one_draw = (flops.expected_covariance_flops("camera") + (P + flops.UNIFORM_FLOPS)
                + (flops.NORMAL_PAIR_FLOPS + 5 + 8 + 4)
                + (flops.exp_weights_flops(P) + flops.moments_flops(P)
                   + flops.detection_update_flops(P))
                + flops.belief_entropy_flops(P) + 2)
    assert d_draw == 5 * one_draw
    # LiDAR candidates are cheaper (range test instead of a projection)
    kinds = ["camera"] * 3 + ["lidar"] * 2
    assert f(kinds, P, 4) < f(5, P, 4)
    (d_sensor,) = per_sensor
    assert d_sensor > 4 * one_draw  # each candidate costs its draws and more
    with pytest.raises(ValueError):
        f(5, P, 0)


def test_tracking_detection_ratio_zero_vs_one_differs_by_one_detection_update():
    P = 500
    base = {"detection_ratio": 0.0, "missed_update_ratio": 0.0, "resampling_ratio": 0.0}
    t0 = flops.tracking_flops(base, P)
    t1 = flops.tracking_flops(base | {"detection_ratio": 1.0}, P)
    # gate (R symmetrised 2, Mahalanobis 18, compare 1) + likelihood (7 + 13 P) + normalise (6 P + 4)
    assert t1 - t0 == flops.detection_update_flops(P) == 21 + 7 + 13 * P + 6 * P + 4
    # one missed-detection update with one missing LiDAR: p_d (7 P + 2 P combine) + update (12 P + 4)
    tm = flops.tracking_flops(base | {"missed_update_ratio": 1.0, "mean_missed_lidar": 1.0,
                                      "mean_missed_camera": 0.0}, P)
    assert tm - t0 == 9 * P + 12 * P + 4
    tr = flops.tracking_flops(base | {"resampling_ratio": 1.0}, P)
    assert tr - t0 == flops.resample_flops(P) == 5 * P + 2
    # the always-present part: prediction, prior entropy, estimation with posterior entropy
    assert t0 == flops.predict_flops(P) + flops.belief_entropy_flops(P) + flops.posterior_flops(P)
    with pytest.raises(KeyError):
        flops.tracking_flops({"detection_ratio": 1.0}, P)


def _hand_steps() -> pd.DataFrame:
    """Four decision steps of two selectors with known event counts (3 cameras, 2 LiDARs)."""
    rows = [
        # selector, action, detected, n_meas, n_missed, gated, resampled, select_time_s
        ("always-on", 0b11111, 0b00011, 2, 3, 0, True, 1e-6),
        ("always-on", 0b11111, 0b00000, 0, 5, 0, False, 3e-6),
        ("eig", 0b00001, 0b00001, 1, 0, 0, True, 4e-4),
        ("eig", 0b01000, 0b00000, 0, 1, 0, False, 6e-4),
    ]
    df = pd.DataFrame(rows, columns=["selector", "action", "detected", "n_measurements", "n_missed",
                                     "gated", "resampled", "select_time_s"])
    return df.assign(decision=True, pf_initialized=True, layout="nominal")


def test_event_ratios_and_table_from_a_hand_made_log():
    kinds = ["camera", "camera", "camera", "lidar", "lidar"]
    steps = _hand_steps()
    r = flops.event_ratios(steps, kinds).set_index("selector")
    assert r.loc["always-on", "detection_ratio"] == 0.5
    assert r.loc["always-on", "mean_measurements"] == 1.0
    assert r.loc["always-on", "mean_extra_updates"] == 0.5  # one step with 2 detections
    assert r.loc["always-on", "mean_missed_camera"] == (1 + 3) / 2  # bit 2; bits 0-2
    assert r.loc["always-on", "mean_missed_lidar"] == (2 + 2) / 2
    assert r.loc["eig", "mean_missed_lidar"] == 0.5 and r.loc["eig", "mean_missed_camera"] == 0
    tab = flops.flops_table(steps, ["always-on", "eig"], kinds, 100, 2).set_index("selector")
    assert tab.loc["always-on", "selection_flops"] == 0
    assert tab.loc["eig", "selection_flops"] == flops.eig_flops(kinds, 100, 2)
    assert (tab["feature_flops"] == 0).all()
    np.testing.assert_allclose(tab["total_flops"], tab["selection_flops"] + tab["tracking_flops"])
    for name in ("always-on", "eig"):
        assert tab.loc[name, "tracking_flops"] == flops.tracking_flops(r.loc[name], 100, kinds)
    np.testing.assert_allclose(tab.loc["eig", "select_time_us"], 500.0)
    assert tab.loc["always-on", "n_decision_steps"] == 2
    # a ratios table instead of a log: same FLOPs, no wall time
    tab2 = flops.flops_table(r.reset_index(), ["always-on", "eig"], kinds, 100, 2)
    assert "select_time_us" not in tab2
    np.testing.assert_allclose(tab2["total_flops"], tab["total_flops"].to_numpy())


def test_policy_row_lists_feature_computation_separately():
    kinds = ["camera", "camera", "camera", "lidar", "lidar"]
    steps = _hand_steps()
    steps.loc[steps["selector"] == "eig", "selector"] = "my-policy"
    tab = flops.flops_table(steps, [{"name": "my-policy", "kind": "policy"}], kinds, 500, 4)
    row = tab.iloc[0]
    assert row["selection_flops"] == flops.policy_flops(5).total
    # per particle: exp of the weight, camera (30) / LiDAR (7) coverage test, mass (2 per sensor)
    P = 500
    per_particle = 1 + 3 * 30 + 2 * 7 + 5 * 2
    assert row["feature_flops"] == flops.feature_flops(kinds, P)
    assert per_particle * P < row["feature_flops"] < per_particle * P + 1000
    assert row["total_flops"] == row["selection_flops"] + row["feature_flops"] + row["tracking_flops"]
