"""Fast checks of the speed-coloured renderers on small synthetic trajectories."""

from __future__ import annotations

from pathlib import Path

import imageio.v2 as iio2
import imageio.v3 as iio3
import numpy as np
import pytest

from matgns.data.trajectory import KINEMATIC_TYPE, SAND_TYPE, Trajectory
from matgns.viz import animate, default_times, material_label, nearest_frames, particle_speeds, snapshot_grid

G = 9.81


def _column(n_side: int = 15, h0: float = 0.3, l0: float = 0.2) -> np.ndarray:
    xs = np.linspace(0.02, 0.02 + l0, n_side)
    ys = np.linspace(0.1, 0.1 + h0, n_side)
    return np.stack(np.meshgrid(xs, ys), axis=-1).reshape(-1, 2)


def free_fall(frames: int = 12, frame_dt: float = 0.01, vx: float = 0.0, n_side: int = 15) -> Trajectory:
    """Particles of a column falling freely from rest (plus an optional constant horizontal velocity)."""
    x0 = _column(n_side)
    t = np.arange(frames)[:, None] * frame_dt
    pos = np.repeat(x0[None], frames, axis=0)
    pos[..., 0] += vx * t
    pos[..., 1] -= 0.5 * G * t**2
    return Trajectory(
        name="fall",
        positions=pos,
        particle_type=np.full(len(x0), SAND_TYPE),
        material={"friction_angle": 30.0, "cohesion": 100.0},
        scene={"H0": 0.3, "L0": 0.2, "g": G, "frame_dt": frame_dt},
    )


def test_speed_constant_velocity_exact():
    v = np.array([0.3, -0.4])
    x0 = _column(5)
    t = np.arange(7)[:, None, None] * 0.02
    traj = Trajectory("cv", x0[None] + v * t, np.full(len(x0), SAND_TYPE), scene={"frame_dt": 0.02})
    np.testing.assert_allclose(particle_speeds(traj), 0.5, rtol=1e-4)


def test_speed_free_fall_matches_analytic():
    traj = free_fall(frames=10, vx=0.5)
    t = np.arange(10) * 0.01
    expected = np.hypot(0.5, G * t)[:, None]
    speeds = particle_speeds(traj)
    assert speeds.shape == (10, traj.num_particles)
    # float32 positions limit the precision of the differences (~1e-7 m / 0.01 s).
    np.testing.assert_allclose(speeds, np.broadcast_to(expected, speeds.shape), atol=2e-4)


def test_speed_two_and_one_frames():
    traj = free_fall(frames=2)
    np.testing.assert_allclose(particle_speeds(traj), 0.5 * G * 0.01, rtol=1e-3)
    assert np.all(particle_speeds(free_fall(frames=1)) == 0)


def test_nearest_frames_normalised_and_physical():
    traj = free_fall(frames=50, frame_dt=0.01)
    tau = traj.tau_c  # sqrt(0.3 / 9.81) = 0.1749 s -> 17.49 frames
    assert nearest_frames(traj, [0.0, 0.5, 1.0, 2.0, 4.0]) == [0, 9, 17, 35, 49]  # 4 tau_c clips to last
    assert round(1.0 * tau / 0.01) == 17
    assert nearest_frames(traj, [0.0, 0.104, 0.106, 10.0], normalised_time=False) == [0, 10, 11, 49]


def test_default_times_clip_to_shortest():
    long, short = free_fall(frames=80), free_fall(frames=40)  # 0.79 s ~ 4.5 tau_c and 0.39 s ~ 2.2 tau_c
    assert default_times([long]) == [0.0, 0.5, 1.0, 2.0, 4.0]
    assert default_times([long, short]) == [0.0, 0.5, 1.0, 2.0]
    np.testing.assert_allclose(default_times([short], normalised_time=False), np.linspace(0, 0.39, 5))


def test_material_label():
    assert material_label(free_fall(frames=1)) == "φ=30°, c=0.1 kPa"
    traj = free_fall(frames=1)
    traj.material = {}
    assert material_label(traj) == "fall"


def test_snapshot_grid_png_size(tmp_path: Path):
    a, b = free_fall(frames=40), free_fall(frames=40, vx=0.5)
    out = snapshot_grid(
        [a, b],
        tmp_path / "grid.png",
        times=[0.0, 1.0, 2.0],
        labels=["truth", "model"],
        figsize=(6.0, 4.0),
        dpi=80,
    )
    img = iio3.imread(out)
    assert out == tmp_path / "grid.png"
    assert img.shape[:2] == (320, 480)
    assert img.std() > 0  # not blank
    assert [p.name for p in tmp_path.iterdir()] == ["grid.png"]  # no temp file left behind


def test_snapshot_grid_default_times_single(tmp_path: Path):
    traj = free_fall(frames=40)  # 0.39 s ~ 2.2 tau_c: default times 0, 0.5, 1, 2 remain
    out = snapshot_grid(traj, tmp_path / "sub" / "one.png", dpi=50, panel_size=2.0)
    h, w = iio3.imread(out).shape[:2]
    assert abs(w - (2.0 * 4 + 1.1) * 50) <= 1 and abs(h - (2.0 + 0.45 + 0.1) * 50) <= 1


def test_animate_gif_frames_and_size(tmp_path: Path):
    traj = free_fall(frames=13)
    out = animate(traj, tmp_path / "a.gif", fps=10, stride=2, figsize=(3.0, 2.5), dpi=60)
    frames = iio3.imread(out, index=None)
    assert frames.shape[0] == 7  # frames 0, 2, ..., 12
    assert frames.shape[1:3] == (150, 180)


def test_animate_side_by_side_mp4(tmp_path: Path):
    pytest.importorskip("imageio_ffmpeg")
    kin = free_fall(frames=6)
    kin.particle_type[:10] = KINEMATIC_TYPE  # kinematic particles are drawn grey
    out = animate([free_fall(frames=8), kin], tmp_path / "b.mp4", fps=10, figsize=(5.0, 2.5), dpi=60)
    reader = iio2.get_reader(out, format="FFMPEG")
    try:
        frames = [f for f in reader]
    finally:
        reader.close()
    assert len(frames) > 0
    assert frames[0].shape[:2] == (160, 304)  # 150 x 300 padded to multiples of 16


def test_unsupported_suffix(tmp_path: Path):
    with pytest.raises(ValueError, match=r"\.avi.*\.gif, \.mp4"):
        animate(free_fall(frames=3), tmp_path / "x.avi")
    assert not list(tmp_path.iterdir())


def test_mp4_without_ffmpeg_is_clear(tmp_path: Path, monkeypatch: pytest.MonkeyPatch):
    import imageio_ffmpeg

    def missing() -> str:
        raise RuntimeError("No ffmpeg exe could be found")

    monkeypatch.setattr(imageio_ffmpeg, "get_ffmpeg_exe", missing)
    with pytest.raises(RuntimeError, match="MP4 output needs ffmpeg"):
        animate(free_fall(frames=3), tmp_path / "x.mp4")


def test_failed_render_leaves_nothing(tmp_path: Path, monkeypatch: pytest.MonkeyPatch):
    import matgns.viz.render as render

    real, calls = render._canvas_rgb, []

    def flaky(fig):
        calls.append(1)
        if len(calls) > 2:
            raise KeyboardInterrupt  # an interrupted render, after some frames were written
        return real(fig)

    (tmp_path / "c.gif").write_bytes(b"old")
    monkeypatch.setattr(render, "_canvas_rgb", flaky)
    with pytest.raises(KeyboardInterrupt):
        animate(free_fall(frames=5), tmp_path / "c.gif")
    assert [p.name for p in tmp_path.iterdir()] == ["c.gif"]
    assert (tmp_path / "c.gif").read_bytes() == b"old"  # the previous file is untouched
