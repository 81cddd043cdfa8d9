"""FLOP accounting: the actor against 2·Σ(in·out) + extras, EIG-SS and PF scaling, the table."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pandas as pd
import pytest
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.policies import ActorCriticPolicy

from marinabench.analysis import flops
from marinabench.core import flop_count as fc
from marinabench.core.flop_count import CostInputs, FlopItem
from marinabench.selection import cost
from marinabench.selection.cost import selector_cost

N_SENSORS = 5
OBS = 11 + 9 * N_SENSORS  # 56


def _relu_policy():
    """An SB3 actor-critic policy like the paper's, with ReLU activations."""
    return ActorCriticPolicy(gym.spaces.Box(0.0, 1.0, (OBS,), np.float32),
                             gym.spaces.Discrete(N_SENSORS), lambda _: 3e-4,
                             net_arch={"pi": [128, 128], "vf": [128, 128]},
                             activation_fn=torch.nn.ReLU)


def _dummy_ppo():
    """An untrained SB3 PPO with the paper's architecture on a 56-d Box / Discrete(5) env."""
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
    tanh = fc.TANH_FLOPS * (128 + 128)
    norm = fc.NORMALISATION_FLOPS_PER_INPUT * 56
    argmax = N_SENSORS - 1
    p = cost.policy_flops(N_SENSORS)
    assert p.layers == tuple(layers)
    assert p.matmul == matmul  # FlopCounterMode: 2 FLOPs per multiply-add, critic not run
    assert (p.bias, p.activation, p.normalisation, p.argmax) == (bias, tanh, norm, argmax)
    assert p.total == matmul + bias + tanh + norm + argmax
    assert sum(i.flops for i in p.items()) == p.total
    # the documented constants: tanh via exp, normalisation (x - mu) * (1/sigma) clipped
    assert fc.TANH_FLOPS == 5 and fc.NORMALISATION_FLOPS_PER_INPUT == 4


def test_actor_flops_of_a_saved_model_and_other_widths(tmp_path):
    model = _dummy_ppo()
    model.save(tmp_path / "ppo.zip")
    built = cost.policy_flops(N_SENSORS)
    assert cost.policy_flops(N_SENSORS, model=model).total == built.total
    assert cost.policy_flops(N_SENSORS, model=tmp_path / "ppo.zip").total == built.total
    relu = cost.policy_flops(N_SENSORS, model=_relu_policy())
    assert relu.activation == 256 and relu.activation_name == "ReLU"
    small = cost.policy_flops(3, hidden=(64,))
    assert small.matmul == 2 * (38 * 64 + 64 * 3)
    assert small.total == small.matmul + (64 + 3) + 5 * 64 + 4 * 38 + 2
    with pytest.raises(ValueError, match="actions"):
        cost.policy_flops(4, model=model)


def test_eig_flops_linear_in_sensors_and_draws():
    P = 500

    def f(n, p, m):  # the Cartesian model (first-order cameras); image-space: tests below
        return cost.eig_flops(n, p, m, "first_order")

    per_sensor = {f(n + 1, P, 4) - f(n, P, 4) for n in range(1, 8)}
    assert len(per_sensor) == 1  # exactly the same increment per candidate sensor
    per_draw = {f(5, P, m + 1) - f(5, P, m) for m in range(1, 8)}
    assert len(per_draw) == 1
    (d_draw,) = per_draw
    assert d_draw == 5 * (f(1, P, 2) - f(1, P, 1))  # one more draw per candidate: N-fold
    # a draw: measurement covariance, particle draw, noise, a simulated detection update with
    # fresh moments for the gate, its entropy, its IG and share of the mean (camera candidates)
    one_draw = (fc.expected_covariance_flops("camera") + (P + fc.UNIFORM_FLOPS)
                + (fc.NORMAL_PAIR_FLOPS + 5 + 8 + 4)
                + (fc.exp_weights_flops(P) + fc.moments_flops(P)
                   + fc.detection_update_flops(P))
                + fc.belief_entropy_flops(P) + 2)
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
    t0 = flops.tracking_flops(base, P, None, "first_order")
    t1 = flops.tracking_flops(base | {"detection_ratio": 1.0}, P, None, "first_order")
    # gate (R symmetrised 2, Mahalanobis 18, compare 1) + likelihood (7 + 13 P) + normalise (6 P + 4)
    assert t1 - t0 == fc.detection_update_flops(P) == 21 + 7 + 13 * P + 6 * P + 4
    # one missed-detection update with one missing LiDAR: p_d (7 P + 2 P combine) + update (12 P + 4)
    tm = flops.tracking_flops(base | {"missed_update_ratio": 1.0, "mean_missed_lidar": 1.0,
                                      "mean_missed_camera": 0.0}, P, None, "first_order")
    assert tm - t0 == 9 * P + 12 * P + 4
    tr = flops.tracking_flops(base | {"resampling_ratio": 1.0}, P)
    assert tr - t0 == fc.resample_flops(P) == 5 * P + 2
    # the always-present part: prediction, prior entropy, estimation with posterior entropy
    assert t0 == fc.predict_flops(P) + fc.belief_entropy_flops(P) + fc.posterior_flops(P)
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


def _table(steps, selectors, kinds, n_particles, n_draws, camera_likelihood=fc.DEFAULT_CAMERA_LIKELIHOOD):
    """flops_table of the project's selectors' stated costs."""
    inputs = CostInputs(tuple(kinds), n_particles, n_draws, camera_likelihood)
    return flops.flops_table(steps, flops.flops_breakdown(steps, selectors, inputs, selector_cost), kinds)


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
    tab = _table(steps, ["always-on", "eig"], kinds, 100, 2).set_index("selector")
    assert tab.loc["always-on", "selection_flops"] == 0
    assert tab.loc["eig", "selection_flops"] == cost.eig_flops(kinds, 100, 2)
    assert (tab["feature_flops"] == 0).all()
    np.testing.assert_allclose(tab["total_flops"], tab["selection_flops"] + tab["tracking_flops"])
    for name in ("always-on", "eig"):
        assert tab.loc[name, "tracking_flops"] == flops.tracking_flops(r.loc[name], 100, kinds)
    np.testing.assert_allclose(tab.loc["eig", "select_time_us"], 500.0)
    assert tab.loc["always-on", "n_decision_steps"] == 2
    # a ratios table instead of a log: same FLOPs, no wall time
    tab2 = _table(r.reset_index(), ["always-on", "eig"], kinds, 100, 2)
    assert "select_time_us" not in tab2
    np.testing.assert_allclose(tab2["total_flops"], tab["total_flops"].to_numpy())


def test_policy_row_lists_feature_computation_separately():
    kinds = ["camera", "camera", "camera", "lidar", "lidar"]
    steps = _hand_steps()
    steps.loc[steps["selector"] == "eig", "selector"] = "my-policy"
    tab = _table(steps, [{"name": "my-policy", "kind": "policy"}], kinds, 500, 4)
    row = tab.iloc[0]
    assert row["selection_flops"] == cost.policy_flops(5).total
    # per particle: exp of the weight, camera (30) / LiDAR (7) coverage test, mass (2 per sensor)
    P = 500
    per_particle = 1 + 3 * 30 + 2 * 7 + 5 * 2
    assert row["feature_flops"] == cost.feature_flops(kinds, P)
    assert per_particle * P < row["feature_flops"] < per_particle * P + 1000
    assert row["total_flops"] == row["selection_flops"] + row["feature_flops"] + row["tracking_flops"]


# ------------------------------------------------------------------------------------------------
# Kind-aware detections: image-space camera likelihood vs the Cartesian one
# ------------------------------------------------------------------------------------------------
NOMINAL = ["camera"] * 3 + ["lidar"] * 2
RATIOS_ROW = {"detection_ratio": 0.6, "missed_update_ratio": 0.5, "resampling_ratio": 0.2,
              "mean_measurements": 0.9, "mean_gated": 0.3}


def test_cartesian_counts_pinned_to_before_the_image_space_likelihood():
    """Totals computed on 8e9dd6b (before kind-aware counts): LiDAR and first-order cameras keep
    them exactly."""
    P = 500
    assert fc.GATE_FLOPS == 21
    for kind in ("lidar", "camera"):
        lik = "image" if kind == "lidar" else "first_order"  # LiDAR ignores the camera setting
        assert fc.gate_flops(kind, lik) == 21
        assert fc.likelihood_flops(P, kind, lik) == 7 + 13 * P == 6507
        assert fc.detection_update_flops(P, kind, lik) == 9532
    assert fc.detection_update_flops(P) == 9532  # default kind: the Cartesian (LiDAR) model
    assert cost.eig_flops(NOMINAL, P, 4, "first_order") == 1290407
    assert cost.eig_flops(5, P, 4, "first_order") == 1313999
    assert cost.eig_flops(["lidar"] * 2, P, 4) == cost.eig_flops(["lidar"] * 2, P, 4, "first_order") == 502307
    assert flops.tracking_flops(RATIOS_ROW, P, NOMINAL, "first_order") == 120940
    assert flops.tracking_flops(RATIOS_ROW, P, None, "first_order") == 123240


def test_image_space_camera_counts_by_hand():
    P = 500
    # tracker._camera_pixel: dx, dy 2; z_c 4; rho^2 3; behind/horizon test 3; u 6; v 7;
    # rows = max(v - v_h, 0) 2; sigma = s0 (1 + sqrt(rho^2)/s_r)(1 + g exp(-rows/s_h)) 3 + 5 + 2
    pixel = 2 + 4 + 3 + 3 + 6 + 7 + 2 + (3 + 5 + 2)
    assert fc.CAMERA_PIXEL_FLOPS == pixel == 37
    # _camera_gate_d2_row: pixel of the mean 37; dx, dy 2; x_c, y_c, z_c 3 + 4 + 4; 1/z_c^2 2;
    # H 4 x 5; Sigma sym 2; H Sigma 4 x 3; sigma^2 1; S 4 + 3 + 4; residual 2; quad form 9 + 3 + 1;
    # and the compare d2 <= gate in _camera_detection_row 1
    gate = 37 + 2 + 11 + 2 + 20 + 2 + 12 + 1 + 11 + 2 + 13 + 1
    assert fc.gate_flops("camera", "image") == fc.CAMERA_GATE_FLOPS == gate == 114
    # per particle: pixel 37; du, dv 2; -0.5 (du^2 + dv^2)/sig^2 - 2 log sig 9; log_w += 1
    assert fc.likelihood_flops(P, "camera", "image") == (37 + 2 + 9 + 1) * P == 24500
    assert fc.likelihood_flops(P, "camera") == 24500  # "image" is the tracker's default
    assert fc.detection_update_flops(P, "camera", "image") == 114 + 49 * P + 6 * P + 4 == 27618
    assert fc.likelihood_flops(P, "camera", "image") > fc.likelihood_flops(P, "camera", "first_order")
    # EIG-SS's simulated pixel: project 19; range norm 2 + 4; pixel_sigma 2 + 2 + 5 + 2; u, v + sig n 4
    assert fc.simulated_pixel_flops() == 19 + 6 + 11 + 4 == 40
    with pytest.raises(ValueError):
        fc.likelihood_flops(P, "radar")
    with pytest.raises(ValueError):
        fc.gate_flops("camera", "second_order")


def test_eig_image_adds_pixel_and_image_update_per_camera_draw():
    P, M = 500, 4
    before = cost.eig_flops(NOMINAL, P, M, "first_order")
    after = cost.eig_flops(NOMINAL, P, M, "image")
    per_camera_draw = (fc.simulated_pixel_flops()
                       + fc.detection_update_flops(P, "camera", "image")
                       - fc.detection_update_flops(P, "camera", "first_order"))
    assert after - before == 3 * M * per_camera_draw == 217512
    assert after == cost.eig_flops(NOMINAL, P, M) == 1507919  # default: "image"
    # unknown kinds stay the dearer model: all cameras cost more than the nominal mix
    assert cost.eig_flops(5, P, M) > after
    items = {i.item: i for i in cost.eig_items(NOMINAL, P, M)}
    upd = [i for i in items.values() if i.item.startswith("EIG-SS: simulated detection update")]
    assert sorted(i.count for i in upd) == [2 * M, 3 * M]
    assert sum(i.flops for i in cost.eig_items(NOMINAL, P, M)) == after


def test_tracking_detections_split_by_kind():
    P = 500
    lidar_only = {"detection_ratio": 1.0, "missed_update_ratio": 0.0, "resampling_ratio": 0.0,
                  "mean_measurements": 1.0, "mean_gated": 1.0,
                  "mean_measurements_lidar": 1.0, "mean_gated_lidar": 1.0}
    cam_only = lidar_only | {"mean_measurements_lidar": 0.0, "mean_gated_lidar": 0.0,
                             "mean_measurements_camera": 1.0, "mean_gated_camera": 1.0}
    t_l = flops.tracking_flops(lidar_only, P, NOMINAL, "image")
    t_c = flops.tracking_flops(cam_only, P, NOMINAL, "image")
    assert t_c - t_l == (27618 + 114) - (9532 + 21)
    assert flops.tracking_flops(cam_only, P, NOMINAL, "first_order") == t_l
    # no per-kind columns: split in layout proportions (3/5 cameras); no layout: all cameras
    t_mix = flops.tracking_flops(RATIOS_ROW, P, NOMINAL, "image")
    extra = 0.9 * 0.6 * (27618 - 9532) + 0.3 * 0.6 * (114 - 21)
    np.testing.assert_allclose(t_mix - flops.tracking_flops(RATIOS_ROW, P, NOMINAL, "first_order"), extra)
    assert flops.tracking_flops(RATIOS_ROW, P, None, "image") > t_mix


def test_event_ratios_apportion_detections_by_detected_kind():
    kinds = ["camera", "camera", "camera", "lidar", "lidar"]
    rows = [
        # selector, action, detected, n_meas, n_missed, gated, resampled, select_time_s
        ("a", 0b11111, 0b01001, 1, 3, 1, False, 1e-6),  # one camera, one LiDAR: 1 applied, 1 gated
        ("a", 0b11111, 0b00011, 2, 3, 0, False, 1e-6),  # two cameras, both applied
        ("b", 0b10000, 0b10000, 0, 0, 1, False, 1e-6),  # one LiDAR, gated
    ]
    steps = pd.DataFrame(rows, columns=["selector", "action", "detected", "n_measurements",
                                        "n_missed", "gated", "resampled", "select_time_s"])
    steps = steps.assign(decision=True, pf_initialized=True, layout="nominal")
    r = flops.event_ratios(steps, kinds).set_index("selector")
    assert r.loc["a", "mean_measurements_camera"] == (0.5 + 2) / 2
    assert r.loc["a", "mean_measurements_lidar"] == 0.5 / 2
    assert r.loc["a", "mean_gated_camera"] == r.loc["a", "mean_gated_lidar"] == 0.5 / 2
    assert r.loc["b", "mean_gated_lidar"] == 1 and r.loc["b", "mean_gated_camera"] == 0
    np.testing.assert_allclose(r["mean_measurements_camera"] + r["mean_measurements_lidar"],
                               r["mean_measurements"])
    t = flops.tracking_items(r.loc["b"], 100, kinds, "image")
    gated = [i for i in t if "gated" in i.item]
    assert [(i.item, i.count, i.flops_each) for i in gated] == [
        ("PF gated detection (lidar, gate only)", 1.0, 21)]
    # the table passes camera_likelihood through to both stages
    tab_f = _table(steps.replace({"selector": {"a": "always-on"}}), ["always-on"],
                   kinds, 100, 2, camera_likelihood="first_order")
    tab_i = _table(steps.replace({"selector": {"a": "always-on"}}), ["always-on"],
                   kinds, 100, 2, camera_likelihood="image")
    assert tab_i["tracking_flops"].iloc[0] > tab_f["tracking_flops"].iloc[0]


def test_the_table_sums_what_each_selector_states_and_adds_tracking():
    """The analysis knows no selector: a selector's own cost statement is what it sums, and it asks
    with the selector's manifest entry and the comparison's inputs."""
    kinds = ["camera", "camera", "camera", "lidar", "lidar"]
    steps = _hand_steps()
    asked = []

    def stated(record, inputs):
        asked.append((dict(record), inputs))
        return [FlopItem("selection", "a stated step", 2, 21.0), FlopItem("features", "its input", 1, 5.0)]

    inputs = CostInputs(tuple(kinds), 100, 2, "image")
    br = flops.flops_breakdown(steps, [{"name": "eig", "kind": "eig", "k": 3}, "always-on"], inputs, stated)
    tab = flops.flops_table(steps, br, kinds).set_index("selector")
    assert [a[0]["name"] for a in asked] == ["eig", "always-on"] and asked[0][0]["k"] == 3
    assert all(a[1] == inputs for a in asked) and asked[1][0]["kind"] == "always-on"
    assert (tab["selection_flops"] == 42.0).all() and (tab["feature_flops"] == 5.0).all()
    r = flops.event_ratios(steps, kinds).set_index("selector")
    assert tab.loc["eig", "tracking_flops"] == flops.tracking_flops(r.loc["eig"], 100, kinds, "image")
    with pytest.raises(ValueError, match="no decision steps"):
        flops.flops_breakdown(steps, ["myopic"], inputs, stated)


def test_the_projects_selectors_state_their_cost():
    inputs = CostInputs(tuple(NOMINAL), 500, 4, "image")
    assert fc.total_flops(selector_cost({"name": "eig", "kind": "eig"}, inputs)) == cost.eig_flops(NOMINAL, 500, 4)
    assert fc.total_flops(selector_cost({"name": "always-on"}, inputs)) == 0
    pol = selector_cost({"name": "p", "kind": "policy", "path": None}, inputs)
    assert {i.stage for i in pol} == {"selection", "features"}
    assert fc.total_flops([i for i in pol if i.stage == "selection"]) == cost.policy_flops(5).total
    joint = selector_cost({"name": "eigx-k2", "kind": "eigx", "k": 2}, inputs)
    assert fc.total_flops(joint) == fc.total_flops(cost.joint_eig_items(NOMINAL, 500, 4, {"kind": "eigx", "k": 2}))
    with pytest.raises(ValueError, match="unknown selector kind"):
        selector_cost({"name": "x", "kind": "plugin"}, inputs)

