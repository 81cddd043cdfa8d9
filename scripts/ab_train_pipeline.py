"""A/B in one process, alternating rounds: `bench train` in two or more modes, all with the tracker's parallel
kernels, paper sizes, ROLL rollouts per run (default 6). Modes: 'plain' (the paper preset), 'plain-sb3-forward'
(plain, acting through SB3's own forward instead of marinabench.training.accel.lean_forward: the same bits), 'pipe' (the update
in its own process), 'pipe-fast' (pipe with update_kernels onednn-fast-tanh).
Usage: ROLL=6 MODES="plain pipe" python scripts/ab_train_pipeline.py ROUNDS (issue 14; README "Training speed").
Each round runs the modes in turn, reversed every other round.
CPU % counts this process, its simulation workers (none by default) and the update process."""
import os
import sys

from marinabench.bench.train import bench_train

MODES = {"plain": {}, "plain-sb3-forward": {}, "pipe": {"pipeline": True},
         "pipe-fast": {"pipeline": True, "update_kernels": "onednn-fast-tanh"}}


def run(mode: str):
    from marinabench.training.accel import lean_forward

    install = lean_forward.install
    if mode == "plain-sb3-forward":
        lean_forward.install = lambda policy: False
    try:
        r = bench_train(rollouts=int(os.environ.get("ROLL", 6)), repeats=1, tracker_parallel=True, **MODES[mode])
    finally:
        lean_forward.install = install
    m = r["median"]
    cpu = 100 * (m["cpu_s"] + m["workers_cpu_s"] + m["update_process_cpu_s"]) / m["wall_s"]
    return m["timesteps"] / m["wall_s"], cpu, m["wall_s"], m["policy_digest"], m["pipeline"]


if __name__ == "__main__":
    modes = os.environ.get("MODES", "plain pipe").split()
    for rnd in range(int(sys.argv[1])):
        for mode in (modes if rnd % 2 == 0 else modes[::-1]):
            sps, cpu, wall, digest, pipe = run(mode)
            extra = "" if pipe is None else (f"  update {pipe['update_wall_s']:.1f} s wall, waited {pipe['wait_s']:.1f} s"
                                             f" ({pipe['updates']} updates)")
            print(f"round {rnd} {mode:17s} {sps:7.0f} steps/s  CPU {cpu:4.0f} %  wall {wall:5.1f} s  digest {digest}"
                  f"{extra}  load {os.getloadavg()[0]:.2f}", flush=True)
