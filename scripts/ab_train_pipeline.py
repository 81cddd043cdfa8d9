"""A/B in one process, alternating rounds: `bench train` plain (paper preset) vs pipelined (the update in its
own process), both with the tracker's parallel kernels, paper sizes, ROLL rollouts per run (default 6).
Usage: ROLL=6 python scripts/ab_train_pipeline.py ROUNDS (issue 14; README "Training speed").
CPU % counts this process, its simulation workers (none by default) and the update process."""
import os
import sys

from marinabench.bench_train import bench_train


def run(mode: str):
    r = bench_train(rollouts=int(os.environ.get("ROLL", 6)), repeats=1, pipeline=(mode == "pipe"),
                    tracker_parallel=True)
    m = r["median"]
    cpu = 100 * (m["cpu_s"] + m["workers_cpu_s"] + m["update_process_cpu_s"]) / m["wall_s"]
    return m["timesteps"] / m["wall_s"], cpu, m["wall_s"], m["policy_digest"], m["pipeline"]


if __name__ == "__main__":
    for rnd in range(int(sys.argv[1])):
        for mode in (("plain", "pipe") if rnd % 2 == 0 else ("pipe", "plain")):
            sps, cpu, wall, digest, pipe = run(mode)
            extra = "" if pipe is None else (f"  update {pipe['update_wall_s']:.1f} s wall, waited {pipe['wait_s']:.1f} s"
                                             f" ({pipe['updates']} updates)")
            print(f"round {rnd} {mode:6s} {sps:7.0f} steps/s  CPU {cpu:4.0f} %  wall {wall:5.1f} s  digest {digest}"
                  f"{extra}  load {os.getloadavg()[0]:.2f}", flush=True)
