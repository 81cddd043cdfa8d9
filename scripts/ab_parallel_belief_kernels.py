"""A/B of the row-parallel belief-mass and missed-p_d kernels inside training (issue 14).

Alternates ``bench_train`` runs (paper preset, 2 rollouts, ``tracker_parallel`` and ``update_kernels:
onednn``) in one process, with those two kernels as they are ("new") or replaced by their serial
versions ("old", the code before commit 4c37eef); the particle filter's own parallel kernels run in
both. Prints steps/s, process CPU and the policy digest per run (the digests must agree: the kernels
are bit-identical) and the new/old ratio per round.

    python scripts/ab_parallel_belief_kernels.py 8
"""
import statistics
import sys

import marinabench.sensing.kernels as sk
import marinabench.sim.simulation as simm
import marinabench.trackers.particle as part
from marinabench.bench.train import bench_train
from marinabench.training.accel.numba_threads import prefer_tbb

print("layer", prefer_tbb())
par = (simm.belief_mass_kernel_parallel, part.missed_pd_scaled_kernel_parallel)
def set_mode(new):
    simm.belief_mass_kernel_parallel = par[0] if new else simm.belief_mass_kernel
    part.missed_pd_scaled_kernel_parallel = par[1] if new else sk.missed_pd_scaled_kernel
res = {True: [], False: []}
for r in range(int(sys.argv[1])):
    for new in (False, True):
        set_mode(new)
        out = bench_train(rollouts=2, repeats=1, tracker_parallel=True, update_kernels="onednn")
        run = out["median"]
        sps = run["timesteps"] / run["wall_s"]
        res[new].append(sps)
        print(f"round {r+1} {'new' if new else 'old'}: {sps:,.0f} steps/s CPU {100*run['cpu_s']/run['wall_s']:.0f} % digest {run['policy_digest']}", flush=True)
ratios = [b / a for a, b in zip(res[False], res[True])]
print("new/old per round:", ", ".join(f"{x:.3f}" for x in ratios), "median", f"{statistics.median(ratios):.3f}")
