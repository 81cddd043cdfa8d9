"""Random streams of a comparison: per-episode selector draws, --seed, stream sites across layouts.

Before SIM v2 the selector stream was not keyed (every episode drew the same "random" sensor at a
given step, whatever the seed), and perturbed layouts drew other noise than their base layout.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from marinabench.evaluation.rollout import run_episodes
from marinabench.selection.selectors import SelectorSpec
from marinabench.sim.simulation import Episode, Simulation, episode_keys
from marinabench.site.geo import World
from marinabench.site.perturb import PerturbationSettings, perturb_layout
from marinabench.site.routes import RouteSplit


def _episodes(routes, world, seed, ids=(0, 1, 2, 3)):
    split = RouteSplit(routes, "train")
    return [Episode.from_split(split, r, seed, world) for r in ids]


def _random_actions(routes, world, seed, ids=(0, 1, 2, 3)):
    """(route, t) → chosen sensor of the random selector, decision steps only."""
    sel = SelectorSpec.parse_list("random")[0].build(len(world.spec.sensors), 56)
    table = run_episodes(world, _episodes(routes, world, seed, ids), sel,
                         meta={"layout": "nominal", "selector": "random", "split": "train", "seed": seed})
    df = table.to_pandas()
    df = df[df["decision"]]
    return {(int(r), int(t)): int(a) for r, t, a in zip(df.route_id, df.t_s, df.action)}


def test_selector_keys_differ_per_episode_and_seed(tiny_routes, world):
    sim = Simulation(world, 4)
    sim.load(np.arange(4), _episodes(tiny_routes, world, 0))
    keys = sim.selector_keys.copy()
    assert (keys != 0).all() and len(set(keys.tolist())) == 4
    sim.load(np.arange(4), _episodes(tiny_routes, world, 1))
    assert not np.isin(sim.selector_keys, keys).any()


def test_random_selector_draws_differ_across_episodes_and_seeds(tiny_routes, world):
    a = _random_actions(tiny_routes, world, seed=0)
    # two episodes at the same step must not share their draw: over the common decision steps the
    # choices of routes 0 and 1 agree about 1/N of the time, not always
    common = sorted({t for r, t in a if r == 0} & {t for r, t in a if r == 1})
    assert len(common) > 40
    agree = np.mean([a[(0, t)] == a[(1, t)] for t in common])
    assert agree < 0.5, agree
    # --seed changes them (the episodes' sensor draws change too, so compare the choices overall)
    b = _random_actions(tiny_routes, world, seed=1)
    shared = sorted(set(a) & set(b))
    assert np.mean([a[k] == b[k] for k in shared]) < 0.5
    # ...and the same seed reproduces them exactly
    assert _random_actions(tiny_routes, world, seed=0) == a


def test_perturbed_layout_shares_its_base_draws_and_other_sites_do_not(tiny_routes, world):
    ep = _episodes(tiny_routes, world, 0, ids=(2,))[0]
    names = [s.name for s in world.spec.sensors]
    base = episode_keys(ep, world.spec.stream_name, names)
    perturbed, _ = perturb_layout(world, 0, 0, PerturbationSettings())
    assert perturbed.name != world.spec.name and perturbed.stream_name == world.spec.name
    same = episode_keys(ep, perturbed.stream_name, [s.name for s in perturbed.sensors])
    assert base[0] == same[0] and base[2] == same[2]
    np.testing.assert_array_equal(base[1], same[1])
    # a distinct site (its own stream name) gets distinct streams
    other = dataclasses.replace(world.spec, name="elsewhere")
    diff = episode_keys(ep, other.stream_name, names)
    assert diff[0] != base[0] and diff[2] != base[2] and not np.isin(diff[1], base[1]).any()
    # sensors are keyed by name: a reordered sensor list keeps every sensor's stream
    rev = episode_keys(ep, world.spec.stream_name, names[::-1])
    np.testing.assert_array_equal(rev[1], base[1][::-1])


def test_matched_noise_across_layouts_on_a_shared_sensor(tiny_routes, world, tmp_path):
    """The perturbation moves sensors; a sensor it leaves in place sees identical detections."""
    perturbed, _ = perturb_layout(world, 0, 0, PerturbationSettings())
    # keep every sensor of the base but one camera's yaw: the others must detect identically
    moved = perturbed.sensors[0]
    spec = dataclasses.replace(world.spec, name="nominal-x", stream_site="nominal",
                               sensors=[moved] + list(world.spec.sensors[1:]))
    path = tmp_path / "nominal-x.yaml"
    import yaml

    from marinabench.core.settings import to_mapping

    data = to_mapping(spec)
    data["land_file"] = str(world.land_file.resolve())
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    w2 = World.load(path)
    rows = {}
    for w in (world, w2):
        sel = SelectorSpec.parse_list("always-on")[0].build(len(w.spec.sensors), 56)
        df = run_episodes(w, _episodes(tiny_routes, w, 0, ids=(0, 1)), sel,
                          meta={"layout": w.spec.name, "selector": "always-on", "split": "train", "seed": 0}).to_pandas()
        rows[w.spec.name] = df.set_index(["route_id", "t_s"])["detected"]
    a, b = rows["nominal"], rows["nominal-x"]
    common = a.index.intersection(b.index)
    mask = ~np.int64(1)  # every sensor but sensor 0 (the moved camera)
    np.testing.assert_array_equal(a[common].to_numpy() & mask, b[common].to_numpy() & mask)


@pytest.mark.parametrize("field", ["name", "stream_site"])
def test_stream_site_is_validated(world, field):
    from marinabench.core.settings import FieldError

    spec = dataclasses.replace(world.spec, **{field: "bad site/../"})
    with pytest.raises(FieldError):
        spec.validate()
