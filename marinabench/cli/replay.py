"""``marinabench replay``: re-run a logged episode exactly and draw its selectors side by side."""

from __future__ import annotations

import importlib.util
import os
import secrets
from dataclasses import dataclass
from pathlib import Path

import click
import numpy as np
from PIL import Image
from tqdm.auto import tqdm

from marinabench.cli.common import (
    InputError,
    on_interrupt,
    overwrite_option,
    quiet_option,
    refuse_existing,
    translate_errors,
)
from marinabench.envs.render import Renderer, strip_limits_of, track_view

VIDEO_MISSING = ("writing .mp4 needs imageio-ffmpeg, an optional extra: pip install 'marinabench[video]' "
                 "(or write a .gif)")
"""The one-line error of ``replay --out X.mp4`` without the extra."""
FORMATS = (".gif", ".mp4")


def _check_out(out: Path, still: float | None) -> str:
    """The output format from ``out``'s suffix, refused early where it cannot be written."""
    suffix = out.suffix.lower()
    if still is not None:
        if suffix != ".png":
            raise InputError(f"--out {out}: --still writes a PNG; give a .png file")
        return ".png"
    if suffix not in FORMATS:
        raise InputError(f"--out {out}: unknown video format {suffix or '(no suffix)'!r}; use .gif or .mp4 "
                         "(or --still T with a .png)")
    if suffix == ".mp4":
        if importlib.util.find_spec("imageio_ffmpeg") is None:
            raise InputError(VIDEO_MISSING)
    return suffix


def _temp_name(out: Path) -> Path:
    """A temporary name beside ``out`` that keeps its suffix (writers pick the format from it)."""
    return out.with_name(f".{out.stem}.{secrets.token_hex(4)}.tmp{out.suffix}")


GIF_COLOURS = 64
"""Colours of a GIF's shared palette: the key colours exactly, the rest by median cut."""


def shared_palette(images, key_colours=None, n_colours: int = GIF_COLOURS):
    """A PIL palette image of ``n_colours``: ``key_colours`` ((C, 3) uint8) exactly, the others by
    median cut of ``images`` (RGB arrays), for every frame of a GIF."""
    keys = np.zeros((0, 3), np.uint8) if key_colours is None else np.unique(np.asarray(key_colours, np.uint8), axis=0)
    width = max(im.shape[1] for im in images)
    rows = np.concatenate([np.pad(im, ((0, 0), (0, width - im.shape[1]), (0, 0)), mode="edge") for im in images])
    cut = Image.fromarray(rows).quantize(max(n_colours - len(keys), 2), method=Image.Quantize.MEDIANCUT,
                                         dither=Image.Dither.NONE)
    used = sorted(index for _, index in cut.getcolors())
    rest = np.asarray(cut.getpalette(), np.uint8).reshape(-1, 3)[used]
    colours = np.concatenate([keys, rest])[:256]
    palette = Image.new("P", (1, 1))
    palette.putpalette(colours.reshape(-1).tolist() + [0, 0, 0] * (256 - len(colours)))
    return palette


def _on_palette(frames, probe, key_colours):
    """``frames`` mapped onto one palette (from the first frame, ``probe`` and the key colours),
    without dithering: a static pixel keeps its colour from frame to frame, so the GIF stores only
    what moved."""
    palette = None
    for frame in frames:
        if palette is None:
            palette = shared_palette([frame] + ([probe] if probe is not None else []), key_colours)
        yield np.asarray(Image.fromarray(frame).quantize(palette=palette, dither=Image.Dither.NONE).convert("RGB"))


MP4_QUALITY = 7
"""imageio's ffmpeg ``quality`` (0–10) of an MP4: libx264 at a variable bit rate, yuv420p."""


def even_size(frame):
    """``frame`` padded to an even height and width by repeating its last row / column: H.264 in
    yuv420p (what players expect) stores colour at half resolution and needs both even. The
    :class:`~marinabench.envs.render.Renderer` makes even frames already, so this is a no-op for them;
    padding, not scaling, keeps every other pixel where it was."""
    h, w = frame.shape[:2]
    if h % 2 == 0 and w % 2 == 0:
        return frame
    return np.pad(frame, ((0, h % 2), (0, w % 2), (0, 0)), mode="edge")


def write_frames(out: Path, frames, fps: float, fmt: str, palette_probe=None, key_colours=None) -> int:
    """Write ``frames`` (an iterable of (H, W, 3) uint8) to ``out`` atomically: to a temporary file
    in the same folder (keeping ``out``'s suffix, from which the writers pick the format), renamed
    when complete; returns the frame count. A GIF's frames share one palette, made from the first
    frame, ``palette_probe`` (an RGB image of other colours to expect) and ``key_colours`` (kept
    exact), and are kept in memory until written (use .mp4 for long clips). An MP4 is H.264
    (libx264, yuv420p, :data:`MP4_QUALITY`) through imageio's ffmpeg plugin and the ffmpeg binary
    of imageio-ffmpeg, frames streamed to it; odd sizes are padded to even (:func:`even_size`)."""
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = _temp_name(out)
    n = 0
    try:
        if fmt == ".png":
            import imageio.v3 as iio  # imageio: heavy, only when writing frames

            for frame in frames:
                iio.imwrite(tmp, frame, extension=".png")
                n += 1
        elif fmt == ".gif":
            import imageio.v3 as iio  # imageio: heavy, only when writing frames

            with iio.imopen(tmp, "w", plugin="pillow", extension=".gif") as writer:
                for frame in _on_palette(frames, palette_probe, key_colours):
                    writer.write(frame, duration=1000.0 / fps, loop=0, optimize=True)
                    n += 1
        else:
            import imageio.v2 as iio2  # imageio: heavy, only when writing frames

            writer = iio2.get_writer(tmp, format="FFMPEG", mode="I", fps=fps, codec="libx264", quality=MP4_QUALITY,
                                     macro_block_size=1, pixelformat="yuv420p")
            try:
                for frame in frames:
                    writer.append_data(even_size(frame))
                    n += 1
            finally:
                writer.close()
        if n == 0:
            raise InputError(f"--out {out}: no frames to write")
        os.replace(tmp, out)
    finally:
        tmp.unlink(missing_ok=True)
    return n


@dataclass(frozen=True)
class ReplayOptions:
    """The options of ``marinabench replay`` as click parses them (their meaning: its ``--help``)."""

    comparison: str
    route_id: int
    selectors_text: str | None
    layout: str | None
    routes_dir: str | None
    start_s: float | None
    end_s: float | None
    every: int
    fps: float
    width_px: int
    view: str
    still_s: float | None
    out_path: str
    overwrite: bool
    quiet: bool


@click.command("replay")
@click.argument("comparison", type=click.Path(file_okay=False))
@click.option("--route", "route_id", type=int, required=True, help="Route id of the episode to replay.")
@click.option("--selectors", "selectors_text", default=None, metavar="A,B,...",
              help="Selectors to draw side by side, by their labels in the comparison [default: all].")
@click.option("--layout", default=None, help="Layout of the episode [default: the comparison's only one].")
@click.option("--routes", "routes_dir", type=click.Path(file_okay=False), default=None,
              help="Route folder [default: the one the manifest records].")
@click.option("--start-s", type=click.FloatRange(min=0), default=None, help="Window start, s [default: 0].")
@click.option("--end-s", type=click.FloatRange(min=0), default=None, help="Window end, s [default: the route's end].")
@click.option("--every", type=click.IntRange(min=1), default=1, show_default=True,
              help="Draw every N-th step (1 s steps).")
@click.option("--fps", type=click.FloatRange(min=0.1, max=60), default=4.0, show_default=True,
              help="Frames per second of the video.")
@click.option("--width", "width_px", type=click.IntRange(min=160, max=4000), default=960, show_default=True,
              help="Frame width in pixels (all columns); the height follows the map.")
@click.option("--view", type=click.Choice(["site", "track"]), default="site", show_default=True,
              help="Map extent: the whole site, or the area around the track in the window.")
@click.option("--still", "still_s", type=click.FloatRange(min=0), default=None, metavar="T",
              help="Write a PNG of the step at T seconds instead of a video.")
@click.option("--out", "out_path", type=click.Path(dir_okay=False), required=True,
              help="Video (.gif; .mp4 with the [video] extra) or, with --still, a .png.")
@overwrite_option()
@quiet_option()
@on_interrupt("interrupted: {out_path} not written")
@translate_errors
def replay(**options):
    """Re-run the logged episode ROUTE of COMPARISON and draw its selectors side by side.

    The episode is re-run from its keys (seed, layout, split, route) with the comparison's recorded
    settings, one run per selector, and checked against the logged rows first: integer and boolean
    columns must be equal, floats within 1e-7 + 1e-7·|logged|; otherwise, or when the comparison
    was made by another simulator version, nothing is drawn and the first differing step and
    column are named. Frames are synchronised: every column shows the same second. Each shows the
    site, the true vessel and its trail, the particle cloud and the estimate (2σ ellipse), each
    sensor's coverage with the active one highlighted, the detections with their 2σ covariance
    ellipses (dotted when gated), and a strip of error, entropy and reward.

    \b
    Example:
      marinabench replay results/compare/main --route 2 --selectors eig,policy --out replay.gif
      marinabench replay results/compare/main --route 2 --start-s 300 --end-s 420 --view track \\
          --width 480 --fps 3 --out replay.mp4          # needs pip install 'marinabench[video]'
      marinabench replay results/compare/main --route 2 --still 350 --out step350.png
    """
    opts = ReplayOptions(**options)
    out = Path(opts.out_path)
    fmt = _check_out(out, opts.still_s)
    refuse_existing(out, opts.overwrite)
    if opts.start_s is not None and opts.end_s is not None and opts.end_s <= opts.start_s:
        raise InputError(f"--end-s {opts.end_s:g} must be after --start-s {opts.start_s:g}")
    # loaded when the command runs, under its Ctrl-C handling: the CLI starts instantly
    from marinabench.evaluation.replay import open_comparison

    source = open_comparison(opts.comparison, opts.layout, opts.routes_dir)
    names = _selector_names(opts, source)
    traces = _rerun_checked(opts, source, names)
    t = traces[0].arrays()["t_s"]
    lo, hi, indices = _frame_steps(opts, traces, t)
    renderer = _renderer(opts, source, traces, names, t, lo, hi)

    def frames():
        with tqdm(total=len(indices), desc="frames", unit="frame", disable=opts.quiet or len(indices) == 1) as bar:
            for i in indices:
                yield renderer.draw(traces, [i] * len(traces))
                bar.update(1)

    n = write_frames(out, frames(), opts.fps, fmt, palette_probe=renderer.palette_probe(),
                     key_colours=renderer.key_colours())
    w, h = renderer.size
    what = (f"step t = {float(t[indices[0]]):g} s" if opts.still_s is not None else
            f"{n} frames, t = {float(t[lo]):g}–{float(t[hi - 1]):g} s, {opts.fps:g} fps")
    click.echo(f"wrote {out} ({w}x{h} px, {what}; {len(traces)} selector(s) re-run and checked against the log)")


def _selector_names(opts: ReplayOptions, source) -> list[str]:
    """The ``--selectors`` to draw (default: all of the comparison's), checked against the width."""
    # loaded when the command runs, under its Ctrl-C handling: the CLI starts instantly

    names = ([s.strip() for s in opts.selectors_text.split(",") if s.strip()] if opts.selectors_text
             else list(source.selectors))
    if not names:
        raise InputError("--selectors: no selector given")
    if len(set(names)) != len(names):
        raise InputError(f"--selectors: duplicate names in {','.join(names)}")
    width_px = opts.width_px
    if width_px < Renderer.min_width(len(names)):
        raise InputError(f"--width {width_px}: frame width {width_px} px is too small for {len(names)} column(s) "
                         f"(at least {Renderer.min_width(len(names))} px)")
    return names


def _rerun_checked(opts: ReplayOptions, source, names: list[str]) -> list:
    """Each selector's re-run of the route (an EpisodeTrace), checked against its logged rows (all
    read, and refused if missing, before any re-run)."""
    # loaded when the command runs, under its Ctrl-C handling: the CLI starts instantly
    from marinabench.evaluation.replay import (
        check_replay,
        logged_rows,
        replay_episode,
        selector_spec,
    )

    route_id = opts.route_id
    specs = [selector_spec(source, n) for n in names]
    logged = [logged_rows(source, n, route_id) for n in names]  # refused before any re-run if missing
    n_steps = logged[0].num_rows
    traces = []
    with tqdm(total=n_steps * len(specs), desc="re-run", unit="step", disable=opts.quiet) as bar:
        for spec, rows in zip(specs, logged):
            bar.set_postfix_str(spec.name)
            trace, columns = replay_episode(source, spec, route_id, progress=bar.update)
            check_replay(columns, rows, spec.name, route_id, Path(opts.comparison))
            traces.append(trace)
    return traces


def _frame_steps(opts: ReplayOptions, traces: list, t: np.ndarray) -> tuple[int, int, list[int]]:
    """The window's step range [lo, hi) and the step indices to draw (``--still``: the one step)."""
    route_id = opts.route_id
    t_last = float(t[-1])
    lo_t = 0.0 if opts.start_s is None else opts.start_s
    hi_t = t_last if opts.end_s is None else min(opts.end_s, t_last)
    if lo_t > t_last:
        raise InputError(f"--start-s {lo_t:g}: route {route_id} ends at {t_last:g} s")
    lo, hi = int(t.searchsorted(lo_t - 1e-9)), int(t.searchsorted(hi_t + 1e-9))
    still_s = opts.still_s
    if still_s is not None:
        if not 0 <= still_s <= t_last:
            raise InputError(f"--still {still_s:g}: route {route_id} runs from 0 to {t_last:g} s")
        return lo, hi, [traces[0].index_of(still_s)]
    indices = list(range(lo, hi, opts.every))
    if not indices:
        raise InputError(f"--start-s {lo_t:g} --end-s {hi_t:g}: no step of route {route_id} in this window")
    return lo, hi, indices


def _renderer(opts: ReplayOptions, source, traces: list, names: list[str], t: np.ndarray, lo: int, hi: int):
    """The renderer of the traces' columns over steps [lo, hi) (``--view``, ``--width``)."""
    # loaded when the command runs, under its Ctrl-C handling: the CLI starts instantly
    from marinabench.analysis.figures import selector_label

    map_view = None if opts.view == "site" else track_view(source.world, traces, lo, hi)
    try:
        return Renderer(source.world, build_sim_sensors(source), len(traces), opts.width_px, view=map_view,
                        t_range=(float(t[lo]), float(t[max(hi - 1, lo)])),
                        strip_limits=strip_limits_of(traces, lo, hi),
                        titles=[f"{selector_label(n)} · route {opts.route_id}" for n in names])
    except ValueError as exc:
        raise InputError(f"--width {opts.width_px}: {exc}") from None


def build_sim_sensors(source):
    """The sensor models of the comparison's layout with its recorded noise overrides (as simulated)."""
    # loaded when the command runs, under its Ctrl-C handling: the CLI starts instantly
    from marinabench.sensing.sensors import build_sensors
    from marinabench.sim.simulation import apply_sensor_noise  # heavy: numba kernels

    world = source.world
    specs = apply_sensor_noise(world.spec.sensors, source.sim_config.sensor_noise)
    return build_sensors(specs, world.sensor_xy_m, world.spec.vessel)
