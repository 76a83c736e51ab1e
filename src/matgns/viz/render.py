"""Speed-coloured particle pictures of column-collapse trajectories: snapshot grids (PNG) and animations.

Figures are built with matplotlib's object API on an Agg canvas (no pyplot, so no global figure registry to
leak and no display needed). Every file is rendered to a temporary name in the destination folder and moved
into place with ``os.replace``, so an interrupted render never leaves a broken file under the final name.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.cm import ScalarMappable
from matplotlib.colors import Normalize
from matplotlib.figure import Figure

from matgns.atomic import atomic_path
from matgns.data.trajectory import KINEMATIC_TYPE, Trajectory

Bounds = tuple[tuple[float, float], tuple[float, float]]

DEFAULT_TIMES: tuple[float, ...] = (0.0, 0.5, 1.0, 2.0, 4.0)  # in units of tau_c
DEFAULT_BOUNDS: Bounds = ((0.0, 1.0), (0.0, 1.0))
ANIMATION_SUFFIXES: tuple[str, ...] = (".gif", ".mp4")
SPEED_LABEL = "speed (m/s)"
WALL_COLOR = "0.15"
KINEMATIC_COLOR = "0.6"


# --------------------------------------------------------------------------------------------- numbers


def particle_speeds(traj: Trajectory) -> np.ndarray:
    """Speed magnitude [T, N] in m/s from finite differences of positions over ``frame_dt``.

    Central differences inside, one-sided (second order when T >= 3) at the two ends, so a free-fall
    (quadratic) trajectory is differentiated exactly. A single frame has zero speed.
    """
    pos = traj.positions.astype(np.float64)
    if traj.num_frames < 2:
        return np.zeros(pos.shape[:2])
    dt = float(traj.scene["frame_dt"])
    vel = np.gradient(pos, dt, axis=0, edge_order=2 if traj.num_frames >= 3 else 1)
    return np.linalg.norm(vel, axis=-1)


def frame_times(traj: Trajectory) -> np.ndarray:
    """Physical time (s) of every saved frame; frame 0 is t = 0."""
    return np.arange(traj.num_frames) * float(traj.scene["frame_dt"])


def nearest_frames(traj: Trajectory, times: Sequence[float], *, normalised_time: bool = True) -> list[int]:
    """Index of the saved frame nearest to each requested time (t/tau_c or s), clipped to the last frame."""
    scale = traj.tau_c if normalised_time else 1.0
    t = np.asarray(times, dtype=np.float64) * scale
    idx = np.rint(t / float(traj.scene["frame_dt"])).astype(np.int64)
    return [int(i) for i in np.clip(idx, 0, traj.num_frames - 1)]


def default_times(trajs: Sequence[Trajectory], *, normalised_time: bool = True) -> list[float]:
    """Snapshot times every trajectory reaches: ``DEFAULT_TIMES`` (t/tau_c) or five evenly spaced seconds."""
    scale = [t.tau_c if normalised_time else 1.0 for t in trajs]
    end = min((t.num_frames - 1) * float(t.scene["frame_dt"]) / k for t, k in zip(trajs, scale, strict=True))
    if not normalised_time:
        return [float(x) for x in np.linspace(0.0, end, 5)]
    half_frame = min(0.5 * float(t.scene["frame_dt"]) / k for t, k in zip(trajs, scale, strict=True))
    return [x for x in DEFAULT_TIMES if x <= end + half_frame]


def material_label(traj: Trajectory) -> str:
    """Short row label such as ``phi=30°, c=0.1 kPa``; falls back to the trajectory name."""
    m = traj.material
    parts = []
    if "friction_angle" in m:
        parts.append(f"φ={float(m['friction_angle']):g}°")
    if "cohesion" in m:
        parts.append(f"c={float(m['cohesion']) / 1000.0:g} kPa")
    return ", ".join(parts) if parts else traj.name


def _sand_mask(traj: Trajectory) -> np.ndarray:
    return traj.particle_type != KINEMATIC_TYPE


def _shared_vmax(trajs: Sequence[Trajectory], speeds: Sequence[np.ndarray]) -> float:
    """Largest non-kinematic speed over all frames and trajectories (one colour scale for everything)."""
    vmax = 0.0
    for traj, speed in zip(trajs, speeds, strict=True):
        sand = _sand_mask(traj)
        if sand.any():
            vmax = max(vmax, float(speed[:, sand].max()))
    return vmax if vmax > 0.0 else 1.0


def _particle_spacing(traj: Trajectory) -> float:
    """Typical initial particle spacing (m): sqrt(bounding-box area / N) of the frame-0 material."""
    pts = traj.positions[0][_sand_mask(traj)]
    if len(pts) < 2:
        return 0.01
    ext = pts.max(axis=0) - pts.min(axis=0)
    area = float(np.prod(ext[:2]))
    return float(np.sqrt(area / len(pts))) if area > 0 else 0.01


# --------------------------------------------------------------------------------------------- drawing


def _as_list(trajectories: Sequence[Trajectory] | Trajectory) -> list[Trajectory]:
    trajs = [trajectories] if isinstance(trajectories, Trajectory) else list(trajectories)
    if not trajs:
        raise ValueError("need at least one trajectory")
    for t in trajs:
        if t.dim != 2:
            raise ValueError(f"only 2D trajectories can be drawn; {t.name!r} has dim={t.dim}")
    return trajs


def _labels(trajs: Sequence[Trajectory], labels: Sequence[str] | None) -> list[str]:
    if labels is None:
        return [material_label(t) for t in trajs]
    if len(labels) != len(trajs):
        raise ValueError(f"got {len(labels)} labels for {len(trajs)} trajectories")
    return list(labels)


def _aspect(bounds: Bounds) -> float:
    (x0, x1), (y0, y1) = bounds
    return (y1 - y0) / (x1 - x0)


def _setup_axes(ax: Axes, bounds: Bounds) -> None:
    """Equal-aspect domain view with the two side walls and the floor drawn, no ticks."""
    (x0, x1), (y0, y1) = bounds
    pad = 0.015 * max(x1 - x0, y1 - y0)
    ax.set_xlim(x0 - pad, x1 + pad)
    ax.set_ylim(y0 - pad, y1 + pad)
    ax.set_aspect("equal", adjustable="box")
    ax.plot([x0, x0, x1, x1], [y1, y0, y0, y1], color=WALL_COLOR, lw=1.5, solid_joinstyle="miter", zorder=3)
    ax.set_xticks([])
    ax.set_yticks([])
    for spine in ax.spines.values():
        spine.set_visible(False)


def _scatter(ax: Axes, traj: Trajectory, frame: int, speed: np.ndarray, cmap: str, norm: Normalize):
    """Draw one frame: material coloured by speed, kinematic particles (if any) grey."""
    sand = _sand_mask(traj)
    pos = traj.positions[frame]
    kin = None
    if (~sand).any():
        kin = ax.scatter(*pos[~sand].T, s=1.0, c=KINEMATIC_COLOR, linewidths=0, zorder=1)
    sc = ax.scatter(*pos[sand].T, s=1.0, c=speed[frame, sand], cmap=cmap, norm=norm, linewidths=0, zorder=2)
    return sc, kin


def _fit_marker_sizes(fig: Figure, panels: Sequence[tuple[Axes, Trajectory, list]], bounds: Bounds) -> None:
    """Size dots so neighbouring particles touch at the panel's final on-screen scale."""
    fig.canvas.draw()  # resolve the layout so the axes' real extents are known
    (x0, x1), (y0, y1) = bounds
    for ax, traj, artists in panels:
        box = ax.get_window_extent()
        pts_per_px = 72.0 / fig.dpi
        pts_per_m = min(box.width / (x1 - x0), box.height / (y1 - y0)) * pts_per_px
        diameter = max(1.15 * _particle_spacing(traj) * pts_per_m, 0.6)  # slight overlap: no grid gaps
        for art in artists:
            if art is not None:
                art.set_sizes([diameter**2])


def _time_title(traj: Trajectory, frame: int) -> str:
    t = frame * float(traj.scene["frame_dt"])
    if "H0" not in traj.scene or "g" not in traj.scene:
        return f"t = {t:.3f} s"
    return f"t/τc = {t / traj.tau_c:.2f}   (t = {t:.3f} s)"


def _colorbar(fig: Figure, axes, cmap: str, norm: Normalize) -> None:
    sm = ScalarMappable(norm=norm, cmap=cmap)
    fig.colorbar(sm, ax=axes, label=SPEED_LABEL, shrink=0.9, pad=0.02)


# --------------------------------------------------------------------------------------------- files


def _check_suffix(path: Path) -> str:
    suffix = path.suffix.lower()
    if suffix not in ANIMATION_SUFFIXES:
        raise ValueError(
            f"unsupported animation suffix {path.suffix!r} for {path.name!r}; "
            f"use one of {', '.join(ANIMATION_SUFFIXES)}"
        )
    return suffix


def _require_ffmpeg() -> None:
    """Fail before rendering anything if MP4 output cannot be encoded."""
    try:
        import imageio_ffmpeg

        imageio_ffmpeg.get_ffmpeg_exe()
    except (ImportError, RuntimeError) as err:
        raise RuntimeError(
            f"MP4 output needs ffmpeg, which was not found ({err}); `pip install imageio-ffmpeg` "
            "(it bundles an ffmpeg binary) or write a .gif instead"
        ) from err


def _canvas_rgb(fig: Figure) -> np.ndarray:
    fig.canvas.draw()
    return np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()


def _pad_to_multiple(frame: np.ndarray, block: int) -> np.ndarray:
    """Pad with white to a multiple of ``block`` pixels (H.264/yuv420p needs even sizes)."""
    h, w = frame.shape[:2]
    ph, pw = (-h) % block, (-w) % block
    if ph == 0 and pw == 0:
        return frame
    return np.pad(frame, ((0, ph), (0, pw), (0, 0)), constant_values=255)


def _write_frames(tmp: Path, suffix: str, frames: Iterator[np.ndarray], fps: float) -> None:
    import imageio.v2 as iio2
    import imageio.v3 as iio3

    if suffix == ".gif":
        # Pillow stores GIF delays in ms (10 ms granularity); loop=0 repeats forever.
        with iio3.imopen(tmp, "w", plugin="pillow", extension=".gif") as f:
            for frame in frames:
                f.write(frame, is_batch=False, duration=1000.0 / fps, loop=0)
        return
    block = 16
    writer = iio2.get_writer(
        tmp,
        format="FFMPEG",
        mode="I",
        fps=fps,
        codec="libx264",
        pixelformat="yuv420p",
        macro_block_size=block,
        quality=7,
    )
    try:
        for frame in frames:
            writer.append_data(_pad_to_multiple(frame, block))
    finally:
        writer.close()


# --------------------------------------------------------------------------------------------- public


def snapshot_grid(
    trajectories: Sequence[Trajectory] | Trajectory,
    path: str | os.PathLike[str],
    *,
    times: Sequence[float] | None = None,
    normalised_time: bool = True,
    labels: Sequence[str] | None = None,
    bounds: Bounds = DEFAULT_BOUNDS,
    cmap: str = "viridis",
    vmax: float | None = None,
    panel_size: float = 2.6,
    figsize: tuple[float, float] | None = None,
    dpi: int = 150,
) -> Path:
    """Grid of speed-coloured snapshots (rows: trajectories, columns: times) saved as PNG.

    ``times`` are t/tau_c when ``normalised_time`` (default ``DEFAULT_TIMES``, keeping only times every row
    reaches) else seconds (default: five evenly spaced); each panel shows its nearest saved frame. All
    panels share one colour scale (0..``vmax``, default the largest speed of any row at any frame).
    """
    trajs = _as_list(trajectories)
    row_labels = _labels(trajs, labels)
    path = Path(path)
    times = list(default_times(trajs, normalised_time=normalised_time) if times is None else times)
    if not times:
        raise ValueError("need at least one time")

    speeds = [particle_speeds(t) for t in trajs]
    norm = Normalize(0.0, vmax if vmax is not None else _shared_vmax(trajs, speeds))
    nrows, ncols = len(trajs), len(times)
    if figsize is None:
        figsize = (panel_size * ncols + 1.1, (panel_size * _aspect(bounds) + 0.45) * nrows + 0.1)

    fig = Figure(figsize=figsize, dpi=dpi, layout="compressed")
    FigureCanvasAgg(fig)
    axes = fig.subplots(nrows, ncols, squeeze=False)
    panels = []
    for r, (traj, speed, label) in enumerate(zip(trajs, speeds, row_labels, strict=True)):
        for c, frame in enumerate(nearest_frames(traj, times, normalised_time=normalised_time)):
            ax = axes[r, c]
            _setup_axes(ax, bounds)
            panels.append((ax, traj, list(_scatter(ax, traj, frame, speed, cmap, norm))))
            ax.set_title(_time_title(traj, frame).replace("   ", "\n"), fontsize=8)
        axes[r, 0].set_ylabel(label, fontsize=9)
    _colorbar(fig, axes, cmap, norm)
    _fit_marker_sizes(fig, panels, bounds)
    with atomic_path(path, keep_suffix=True) as tmp:
        fig.savefig(tmp, format="png", dpi=dpi)
    return path


def animate(
    trajectory_or_list: Sequence[Trajectory] | Trajectory,
    path: str | os.PathLike[str],
    *,
    fps: float = 20,
    stride: int = 1,
    labels: Sequence[str] | None = None,
    bounds: Bounds = DEFAULT_BOUNDS,
    cmap: str = "viridis",
    vmax: float | None = None,
    panel_size: float = 4.0,
    figsize: tuple[float, float] | None = None,
    dpi: int = 100,
    progress: Callable[[int, int], None] | None = None,
) -> Path:
    """Speed-coloured animation, one panel per trajectory side by side, as GIF or MP4 (by suffix).

    Every ``stride``-th frame is drawn; a shorter trajectory holds its last frame. All panels and frames
    share one colour scale. MP4 frames are padded with white to a multiple of 16 pixels for H.264.
    ``progress(i, n)`` is called after each rendered frame, if given.
    """
    path = Path(path)
    suffix = _check_suffix(path)
    if suffix == ".mp4":
        _require_ffmpeg()
    if stride < 1:
        raise ValueError(f"stride must be >= 1; got {stride}")
    if fps <= 0:
        raise ValueError(f"fps must be > 0; got {fps}")
    trajs = _as_list(trajectory_or_list)
    panel_labels = _labels(trajs, labels)
    speeds = [particle_speeds(t) for t in trajs]
    norm = Normalize(0.0, vmax if vmax is not None else _shared_vmax(trajs, speeds))
    if figsize is None:
        figsize = (panel_size * len(trajs) + 1.0, panel_size * _aspect(bounds) + 0.5)

    fig = Figure(figsize=figsize, dpi=dpi, layout="compressed")
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, len(trajs), squeeze=False)[0]
    panels, titles = [], []
    for ax, traj, speed, label in zip(axes, trajs, speeds, panel_labels, strict=True):
        _setup_axes(ax, bounds)
        panels.append((ax, traj, list(_scatter(ax, traj, 0, speed, cmap, norm))))
        titles.append(ax.set_title(f"{label}\n{_time_title(traj, 0)}", fontsize=10))
    _colorbar(fig, axes, cmap, norm)
    _fit_marker_sizes(fig, panels, bounds)
    fig.set_layout_engine("none")  # freeze the layout so panels don't jitter as title text changes

    steps = list(range(0, max(t.num_frames for t in trajs), stride))

    def frames() -> Iterator[np.ndarray]:
        for i, step in enumerate(steps):
            for (_, traj, (sc, kin)), title, speed, label in zip(
                panels, titles, speeds, panel_labels, strict=True
            ):
                frame = min(step, traj.num_frames - 1)
                sand = _sand_mask(traj)
                sc.set_offsets(traj.positions[frame][sand])
                sc.set_array(speed[frame, sand])
                if kin is not None:
                    kin.set_offsets(traj.positions[frame][~sand])
                title.set_text(f"{label}\n{_time_title(traj, frame)}")
            yield _canvas_rgb(fig)
            if progress is not None:
                progress(i + 1, len(steps))

    with atomic_path(path, keep_suffix=True) as tmp:
        _write_frames(tmp, suffix, frames(), fps)
    return path
