"""A/B in one process, alternating rounds: `bench train` plain (paper preset) vs pipelined (simulation in a
worker process), paper sizes, ROLL rollouts per run (default 5). Usage: python scripts/ab_train_pipeline.py ROUNDS
(issue 14; README "Training speed")."""
import os
import sys

from marinabench.bench_train import bench_train


def run(mode):
    r = bench_train(rollouts=int(os.environ.get("ROLL", 5)), repeats=1, pipeline=(mode == "pipe"))
    m = r["median"]
    cpu = 100 * (m["cpu_s"] + m["workers_cpu_s"]) / m["wall_s"]
    return m["timesteps"] / m["wall_s"], cpu, m["wall_s"]

if __name__ == "__main__":
    for rnd in range(int(sys.argv[1])):
        for m in (("plain", "pipe") if rnd % 2 == 0 else ("pipe", "plain")):
            sps, cpu, wall = run(m)
            print(f"round {rnd} {m:6s} {sps:7.0f} steps/s  CPU {cpu:4.0f} %  wall {wall:5.1f} s  "
                  f"load {os.getloadavg()[0]:.2f}", flush=True)
