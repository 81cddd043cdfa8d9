"""Encoding cost of `marinabench replay` frames: GIF (pillow, shared palette) vs MP4 (ffmpeg, H.264).

Re-runs one logged episode as `replay` does, draws the window's frames once per width (drawing
timed separately), then writes them with `marinabench.cli.replay.write_frames` --repeats times per
format and prints the median encode time per frame and the file size, e.g.

    python scripts/replay_encode_cost.py results/compare/replay-demo --route 25 --selectors eig,ig-rlss \
        --start-s 176 --end-s 235 --widths 480,960 --repeats 5 --out /tmp/replay-cost
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("comparison")
    ap.add_argument("--route", type=int, required=True)
    ap.add_argument("--selectors", required=True)
    ap.add_argument("--start-s", type=float, required=True)
    ap.add_argument("--end-s", type=float, required=True)
    ap.add_argument("--widths", default="480,960")
    ap.add_argument("--fps", type=float, default=3.0)
    ap.add_argument("--view", choices=["site", "track"], default="track")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--out", type=Path, required=True, help="folder for the written files")
    a = ap.parse_args()

    from marinabench.analysis.figures import selector_label
    from marinabench.cli.replay import build_sim_sensors, write_frames
    from marinabench.envs.render import Renderer, strip_limits_of, track_view
    from marinabench.evaluation.replay import (
        check_replay,
        logged_rows,
        open_comparison,
        replay_episode,
        selector_spec,
    )

    source = open_comparison(a.comparison)
    names = a.selectors.split(",")
    traces = []
    for name in names:
        trace, cols = replay_episode(source, selector_spec(source, name), a.route)
        check_replay(cols, logged_rows(source, name, a.route), name, a.route, a.comparison)
        traces.append(trace)
    t = traces[0].arrays()["t_s"]
    lo, hi = int(t.searchsorted(a.start_s - 1e-9)), int(t.searchsorted(min(a.end_s, t[-1]) + 1e-9))
    view = None if a.view == "site" else track_view(source.world, traces, lo, hi)
    a.out.mkdir(parents=True, exist_ok=True)
    print("| width | frame (px) | frames | draw ms/frame | format | encode ms/frame (median) | file KiB |")
    print("|---|---|---|---|---|---|---|")
    for width in map(int, a.widths.split(",")):
        renderer = Renderer(source.world, build_sim_sensors(source), len(traces), width, view=view,
                            t_range=(float(t[lo]), float(t[hi - 1])), strip_limits=strip_limits_of(traces, lo, hi),
                            titles=[f"{selector_label(n)} · route {a.route}" for n in names])
        t0 = time.perf_counter()
        frames = [renderer.draw(traces, [i] * len(traces)) for i in range(lo, hi)]
        draw_ms = (time.perf_counter() - t0) / len(frames) * 1e3
        w, h = renderer.size
        for fmt in (".gif", ".mp4"):
            out = a.out / f"route{a.route}_{width}{fmt}"
            times = []
            for _ in range(a.repeats):
                t0 = time.perf_counter()
                n = write_frames(out, iter(frames), a.fps, fmt, palette_probe=renderer.palette_probe(),
                                 key_colours=renderer.key_colours())
                times.append(time.perf_counter() - t0)
            per = statistics.median(times) / n * 1e3
            print(f"| {width} | {w}x{h} | {n} | {draw_ms:.1f} | {fmt[1:].upper()} | {per:.1f} "
                  f"({min(times) / n * 1e3:.1f}–{max(times) / n * 1e3:.1f}) | {out.stat().st_size / 1024:.0f} |")


if __name__ == "__main__":
    main()
