"""``update_kernels: onednn``: the PPO update's MLPs on oneDNN. Checked against torch's own autograd (values
and gradients), acting unchanged bit for bit, the modules and state_dict unchanged, the config field's
validation and record, and a training run that uses it (fresh and resumed)."""

from __future__ import annotations

import dataclasses
import json

import pytest
import torch
from torch import nn

from marinabench.core.settings import ConfigError, FieldError, to_mapping
from marinabench.training.accel import update_kernels
from marinabench.training.config import SPEED_FIELDS, TrainConfig, same_training
from marinabench.training.ppo import make_ppo

pytestmark = pytest.mark.skipif(not update_kernels.onednn_available(), reason="this torch has no oneDNN")


def _mlp(act=nn.Tanh, n_in=56, n_out=5, seed=0):
    torch.manual_seed(seed)
    return nn.Sequential(nn.Linear(n_in, 128), act(), nn.Linear(128, 128), act(), nn.Linear(128, n_out))


KERNEL_CLASSES = {"onednn": update_kernels.KernelMLP, "onednn-fast-tanh": update_kernels.FastTanhKernelMLP}


@pytest.mark.parametrize("kernels", sorted(KERNEL_CLASSES))
@pytest.mark.parametrize("act", [nn.Tanh, nn.ReLU])
def test_values_and_gradients_match_torchs_autograd(act, kernels):
    plain, fast = _mlp(act), _mlp(act)
    assert update_kernels.install(fast, kernels) == 1 and type(fast) is KERNEL_CLASSES[kernels]
    x = torch.randn(300, 56, generator=torch.Generator().manual_seed(1)).requires_grad_()
    x2 = x.detach().clone().requires_grad_()
    y_plain, y_fast = plain(x), fast(x2)
    assert "_LinearAct" in y_fast.grad_fn.name() and "_LinearAct" not in y_plain.grad_fn.name()  # oneDNN ran
    torch.testing.assert_close(y_fast, y_plain, rtol=1e-5, atol=1e-5)
    if kernels == "onednn-fast-tanh" and act is nn.Tanh:  # the rational tanh ran, not torch's or oneDNN's
        with torch.no_grad():
            h = update_kernels._linear(x.detach(), fast[0].weight, fast[0].bias)
            first = update_kernels.linear_act(x.detach(), fast[0], "fast_tanh")
            assert torch.equal(first, update_kernels.fast_tanh_(h.clone())) and not torch.equal(first, torch.tanh(h))
    weights = torch.randn(300, 5, generator=torch.Generator().manual_seed(2))
    (y_plain * weights).sum().backward()
    (y_fast * weights).sum().backward()
    torch.testing.assert_close(x2.grad, x.grad, rtol=1e-4, atol=1e-5)
    for (name, p), (_, q) in zip(plain.named_parameters(), fast.named_parameters()):
        assert q.grad is not None, name
        torch.testing.assert_close(q.grad, p.grad, rtol=1e-4, atol=1e-4, msg=name)


def test_inputs_with_leading_dimensions_run_as_rows():
    """A set policy's MLPs see (batch, sensors, features): the same values and gradients, on oneDNN."""
    plain, fast = _mlp(), _mlp()
    update_kernels.install(fast)
    x = torch.randn(4, 7, 56, generator=torch.Generator().manual_seed(5))
    xp, xf = x.clone().requires_grad_(), x.clone().requires_grad_()
    y_plain, y_fast = plain(xp), fast(xf)
    assert y_fast.shape == (4, 7, 5) and "_LinearAct" in y_fast.grad_fn.next_functions[0][0].name()
    torch.testing.assert_close(y_fast, y_plain, rtol=1e-5, atol=1e-5)
    y_plain.square().sum().backward()
    y_fast.square().sum().backward()
    torch.testing.assert_close(xf.grad, xp.grad, rtol=1e-4, atol=1e-5)
    for p, q in zip(plain.parameters(), fast.parameters()):
        torch.testing.assert_close(q.grad, p.grad, rtol=1e-4, atol=1e-4)


def test_fast_tanh_against_float64_tanh():
    """At most 5 ULP from float64 tanh on a dense grid over [-12, 12] (4.5 measured), exact at 0, ±1 in the
    tails, odd, NaN kept (a NaN policy must still stop training), in place, and only on what it can take."""
    grid = torch.linspace(-12, 12, 400_001)
    ref = torch.tanh(grid.double())
    got = update_kernels.fast_tanh_(grid.clone())
    ulp = (torch.nextafter(ref.float(), torch.tensor(2.0)) - ref.float()).double().abs()
    assert ((got.double() - ref).abs() / ulp).max().item() <= 5.0
    assert torch.equal(got, -update_kernels.fast_tanh_(-grid))
    special = torch.tensor([0.0, float("inf"), -float("inf"), 30.0, -9.0, 1e-30, float("nan")])
    out = update_kernels.fast_tanh_(special.clone())
    assert torch.equal(out[:6], torch.tensor([0.0, 1.0, -1.0, 1.0, -1.0, 1e-30])) and torch.isnan(out[6])
    x = torch.randn(10, 4)
    assert update_kernels.fast_tanh_(x) is x
    for bad in (torch.randn(4, 3).t(), torch.randn(3, dtype=torch.float64)):
        with pytest.raises(ValueError, match="contiguous float32 CPU"):
            update_kernels.fast_tanh_(bad)
    with pytest.raises(ValueError, match="kernels must be one of"):
        update_kernels.install(_mlp(), "fast")


def test_a_second_derivative_is_refused_not_wrong():
    fast = _mlp()
    update_kernels.install(fast)
    x = torch.randn(8, 56, requires_grad=True)
    (g,) = torch.autograd.grad(fast(x).sum(), x, create_graph=True)
    with pytest.raises(RuntimeError, match="once_differentiable|does not require grad"):
        torch.autograd.grad(g.sum(), fast[0].weight)


def test_linear_act_against_a_closed_form():
    """tanh(x Wᵀ + b) and its gradients, written out by hand in float64."""
    gen = torch.Generator().manual_seed(3)
    x, w, b = torch.randn(40, 7, generator=gen), torch.randn(3, 7, generator=gen), torch.randn(3, generator=gen)
    lin = nn.Linear(7, 3)
    with torch.no_grad():
        lin.weight.copy_(w), lin.bias.copy_(b)
    xg = x.clone().requires_grad_()
    y = update_kernels.linear_act(xg, lin, "tanh")
    g = torch.randn(40, 3, generator=gen)
    (y * g).sum().backward()
    x64, w64, b64, g64 = x.double(), w.double(), b.double(), g.double()
    y64 = torch.tanh(x64 @ w64.T + b64)
    dz = g64 * (1 - y64**2)
    torch.testing.assert_close(y.double(), y64, rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(xg.grad.double(), dz @ w64, rtol=1e-4, atol=1e-5)
    torch.testing.assert_close(lin.weight.grad.double(), dz.T @ x64, rtol=1e-4, atol=1e-5)
    torch.testing.assert_close(lin.bias.grad.double(), dz.sum(0), rtol=1e-4, atol=1e-5)


def test_acting_is_unchanged_bit_for_bit_and_the_modules_are_the_same():
    plain, fast = _mlp(), _mlp()
    params_before = [id(p) for p in fast.parameters()]
    keys_before = list(fast.state_dict())
    update_kernels.install(fast)
    assert [id(p) for p in fast.parameters()] == params_before  # an optimiser built before is unaffected
    assert list(fast.state_dict()) == keys_before
    x = torch.rand(50, 56)
    with torch.no_grad():
        assert torch.equal(fast(x), plain(x))  # no autograd: torch's own kernels, as acting runs
    fast64, plain64 = _mlp().double(), _mlp().double()
    update_kernels.install(fast64)
    y = fast64(x.double())  # inputs oneDNN does not take here (float64): torch's own kernels, with autograd too
    assert "_LinearAct" not in y.grad_fn.name() and torch.equal(y.detach(), plain64(x.double()).detach())


def test_install_turns_only_plain_mlps():
    odd = nn.Sequential(nn.Tanh(), nn.Linear(3, 3))  # starts with an activation
    double_act = nn.Sequential(nn.Linear(3, 3), nn.Tanh(), nn.Tanh())
    other = nn.Sequential(nn.Linear(3, 3), nn.LayerNorm(3))
    holder = nn.ModuleDict({"a": odd, "b": double_act, "c": other, "d": _mlp(), "e": nn.Linear(3, 3)})
    assert update_kernels.install(holder) == 1
    assert [type(m).__name__ for m in holder.values()] == ["Sequential"] * 3 + ["KernelMLP", "Linear"]


def test_sb3_policy_gets_its_two_mlps_and_trains_deterministically(tiny_routes):
    from marinabench.bench.train import bench_train

    run = dict(routes=str(tiny_routes), n_envs=3, n_steps=64, rollouts=1, torch_threads=1)
    a = bench_train(**run, update_kernels="onednn")
    b = bench_train(**run, update_kernels="onednn")
    plain = bench_train(**run, update_kernels="aten")
    assert a["cfg"].update_kernels == "onednn" and plain["cfg"].update_kernels == "aten"
    assert a["median"]["policy_digest"] == b["median"]["policy_digest"]  # deterministic for a seed
    assert a["median"]["policy_digest"] != plain["median"]["policy_digest"]  # the update did run on other kernels
    assert a["median"]["gradient_steps"] == plain["median"]["gradient_steps"] > 0

    import gymnasium as gym
    from stable_baselines3.common.vec_env import DummyVecEnv

    env = DummyVecEnv([lambda: gym.make("CartPole-v1")])
    cfg = dataclasses.replace(TrainConfig(), update_kernels="onednn", n_steps=16, batch_size=16, n_envs=1)
    model = make_ppo(cfg, env, seed=0)
    turned = [name for name, m in model.policy.named_modules() if type(m) is update_kernels.KernelMLP]
    assert turned == ["mlp_extractor.policy_net", "mlp_extractor.value_net"]


def test_update_kernels_field():
    cfg = TrainConfig()
    assert cfg.update_kernels == "aten" and "update_kernels" not in to_mapping(cfg)  # older records as before
    on = dataclasses.replace(cfg, update_kernels="onednn")
    assert to_mapping(on)["update_kernels"] == "onednn"
    assert "update_kernels" not in SPEED_FIELDS and not same_training(cfg, on)  # round-off differs: a new run
    assert to_mapping(dataclasses.replace(cfg, update_kernels="onednn-fast-tanh"))["update_kernels"] == "onednn-fast-tanh"
    with pytest.raises(FieldError, match="'mkl': must be one of 'aten', 'onednn', 'onednn-fast-tanh'") as exc:
        dataclasses.replace(cfg, update_kernels="mkl").validate()
    assert exc.value.field_name == "update_kernels"
    with pytest.raises(FieldError, match="device: cpu") as exc:
        dataclasses.replace(cfg, update_kernels="onednn", device="cuda").validate()
    assert exc.value.field_name == "update_kernels"


def test_cli_offers_every_kernel_the_config_takes():
    from marinabench.cli import main
    from marinabench.training.config import UPDATE_KERNELS

    for group, name in (("train", None), ("bench", "train")):
        cmd = main.get_command(None, group) if name is None else main.get_command(None, group).commands[name]
        (opt,) = [p for p in cmd.params if p.name == "update_kernels"]
        assert tuple(opt.type.choices) == UPDATE_KERNELS, group


def test_cli_refuses_an_unknown_kernel(tmp_path):
    from click.testing import CliRunner

    from marinabench.cli import main

    res = CliRunner().invoke(main, ["train", "--layout", "nominal", "--routes", "routes/nominal",
                                    "--update-kernels", "mkl", "--out", str(tmp_path / "r")])
    assert res.exit_code == 2 and "'mkl' is not one of 'aten', 'onednn'" in res.output, res.output
    res = CliRunner().invoke(main, ["bench", "train", "--update-kernels", "fast"])
    assert res.exit_code == 2 and "--update-kernels" in res.output


@pytest.mark.parametrize("kernels", sorted(KERNEL_CLASSES))
def test_training_with_onednn_fresh_and_resumed(tiny_routes, tmp_path, monkeypatch, kernels):
    """The field reaches the trained model when the run starts and again when it is resumed, and so does
    the lean acting forward (``lean_forward``)."""
    import marinabench.training.train as tr
    from marinabench.training import checkpoints as ck
    from marinabench.training.accel import Accel, lean_forward
    from marinabench.training.config import load_train_config

    cfg = dataclasses.replace(load_train_config("quick"), update_kernels=kernels, total_timesteps=2000, n_envs=4,
                              n_steps=250, batch_size=500, n_epochs=2, eval_every_steps=1000, eval_routes=2)
    seen = []
    real = Accel.install

    def spy(self, model):
        out = real(self, model)
        seen.append(sorted(n for n, m in out.policy.named_modules() if type(m) is KERNEL_CLASSES[kernels]))
        assert isinstance(out.policy.__dict__.get("forward"), lean_forward._LeanForward)
        return out

    monkeypatch.setattr(Accel, "install", spy)
    real_eval, calls = ck.evaluate_and_checkpoint, {"n": 0}

    def interrupt_after_first(*args, **kwargs):
        out = real_eval(*args, **kwargs)
        calls["n"] += 1
        if calls["n"] == 1:
            raise KeyboardInterrupt
        return out

    monkeypatch.setattr(ck, "evaluate_and_checkpoint", interrupt_after_first)
    run = tmp_path / "run"
    with pytest.raises(KeyboardInterrupt):
        tr.train("nominal", str(tiny_routes), cfg, run, seed=0, quiet=True)
    monkeypatch.setattr(ck, "evaluate_and_checkpoint", real_eval)
    with pytest.raises(ConfigError, match=f"update_kernels: '{kernels}' in the run, 'aten' here"):  # another run
        tr.train("nominal", str(tiny_routes), dataclasses.replace(cfg, update_kernels="aten"), run, resume=True,
                 quiet=True)
    state = tr.train("nominal", str(tiny_routes), cfg, run, seed=0, resume=True, quiet=True)
    assert state["timesteps"] == 2000
    want = ["mlp_extractor.policy_net", "mlp_extractor.value_net"]
    assert seen == [want, want]  # fresh, then resumed
    assert f"update_kernels: {kernels}\n" in (run / "config.yaml").read_text()
    assert json.loads((run / "manifest.json").read_text())["config"]["train"]["update_kernels"] == kernels


def test_train_without_onednn_refuses_before_writing(tmp_path, monkeypatch):
    """On a torch without oneDNN: exit 2 with the reason, and no run folder left to block a retry."""
    from click.testing import CliRunner

    from marinabench.cli import main

    monkeypatch.setattr(update_kernels, "onednn_available", lambda: False)
    out = tmp_path / "run"
    res = CliRunner().invoke(main, ["train", "--layout", "nominal", "--routes", "routes/nominal", "--config", "quick",
                                    "--update-kernels", "onednn", "--out", str(out)])
    assert res.exit_code == 2, res.output
    assert "update_kernels" in res.output and "no usable oneDNN" in res.output and "Traceback" not in res.output
    assert not out.exists()


def test_seeds_refusal_names_the_changed_field(tmp_path):
    """A five-seed run trained on oneDNN kernels, resumed with the paper preset (torch's kernels): the
    refusal names the field and the flag that continues it."""
    from marinabench.core.run_folder import SEEDS_KIND
    from marinabench.sim.simulation import SIM_VERSION
    from marinabench.training.config import load_train_config
    from marinabench.training.seeds import train_seeds

    paper = load_train_config("paper")
    old = dataclasses.replace(paper, update_kernels="onednn")
    out = tmp_path / "seeds"
    out.mkdir()
    (out / "seeds.json").write_text(json.dumps({"kind": SEEDS_KIND, "format_version": 1, "layout": "nominal",
                                                "routes": "routes/nominal", "sim_version": SIM_VERSION,
                                                "train": to_mapping(old)}))
    with pytest.raises(ConfigError, match=r"update_kernels: 'onednn' in the run, 'aten' here.*--update-kernels"):
        train_seeds("nominal", "routes/nominal", paper, out, [0], resume=True, quiet=True)
