"""Every float32 bit pattern through marinabench's gather-free tanh and oneDNN's fused Linear + tanh:
the only check of all 2³² inputs of that kernel (the tests and ``train`` check intervals).

    python scripts/onednn_tanh_exhaustive.py [--chunk-bits 24]

For each of the 2³² patterns x: oneDNN's 1 x 1 Linear of weight 1 without bias (x·1, exact; -0 comes out +0)
gives the pre-activation, ``onednn_tanh.tanh_`` of it is compared bit for bit with the same Linear with
oneDNN's tanh fused. Prints the machine, the count of patterns that differ (NaNs compared as NaN: any NaN
payload matches any) and the time. ``train`` checks only |x| in [2⁻¹³, 16) (every float the polynomials
evaluate) when it first reads a table; this checks the rest too.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from marinabench.bench.env import header
from marinabench.training.accel import onednn_tanh


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--chunk-bits", type=int, default=24, help="patterns per chunk: 2**CHUNK_BITS")
    args = ap.parse_args()
    table = onednn_tanh.verified()
    if table is None:
        raise SystemExit("the gather-free tanh is not in use on this CPU (onednn_tanh.verified() is None)")
    print(f"{header()}; "
          f"linear below {table.linear_below!r}, 1 from {table.one_from!r}")
    chunk, t0 = 1 << args.chunk_bits, time.perf_counter()
    bits_differ = nan_mismatch = 0
    for first in range(0, 1 << 32, chunk):
        x = np.arange(first, first + chunk, dtype=np.uint64).astype(np.uint32).view(np.float32)
        ours = onednn_tanh.tanh_(onednn_tanh.fused_tanh(x, "none"), table)
        fused = onednn_tanh.fused_tanh(x)
        differ = ours.view(np.uint32) != fused.view(np.uint32)
        both_nan = np.isnan(ours) & np.isnan(fused)
        bits_differ += int(np.count_nonzero(differ & ~both_nan))
        nan_mismatch += int(np.count_nonzero(np.isnan(ours) != np.isnan(fused)))
    print(f"2**32 patterns in {time.perf_counter() - t0:.0f} s: {bits_differ} differ "
          f"(of them NaN against a number: {nan_mismatch})")


if __name__ == "__main__":
    main()
