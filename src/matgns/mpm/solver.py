"""The MPM driver: builds the Warp state for a batch of scenes, steps it and records frames."""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass

import numpy as np
import warp as wp
from tqdm.auto import tqdm

from matgns.data.trajectory import SAND_TYPE, Trajectory
from matgns.mpm import kernels as K
from matgns.mpm.material import MohrCoulomb, cfl_time_step
from matgns.mpm.scene import ColumnScene
from matgns.mpm.warp_setup import init_warp, resolve_device
from matgns.validation import check_ranges

log = logging.getLogger("matgns")

SHAPES = {"linear": K.LINEAR, "quadratic": K.QUADRATIC}
TRANSFERS = ("flip", "apic")
SCHEMES = ("usf", "usl")
CONTACTS = {"unilateral": K.UNILATERAL, "bilateral": K.BILATERAL}
# How a point next to a wall gets its velocity normal to it: from the grid (pic, the default since issue 23) or by the
# FLIP increment like every other component (flip, the behaviour before: material climbs walls it flows into).
WALL_NORMAL_TRANSFERS = ("pic", "flip")
# per_scene: every scene of a launch steps with its own dt, so its trajectory does not depend on its batch-mates (the
# default since issue 27); shared: one dt for the launch, the smallest any scene needs (the behaviour before).
SCENE_TIME_STEPS = ("per_scene", "shared")
GHOST_LAYERS = 2


class SimulationError(RuntimeError):
    """A run that cannot go on (NaN, a point outside the box, a CFL breach); keeps the frames made so far."""

    def __init__(self, message: str, frames: list[np.ndarray] | None = None):
        super().__init__(message)
        self.frames = frames or []


@dataclass(frozen=True)
class SolverConfig:
    """Numerical settings shared by every scene of a run (SI units).

    Defaults follow the reference CB-Geo set-up (cell 0.025 m, linear shape functions, update-stress-first, pure
    FLIP, Cundall damping 0.05, wall friction 0.4, frames every 0.0025 s, 400 frames), except for the walls:
    ``wall_contact="unilateral"`` lets material leave a wall and takes friction from the contact impulse, where
    CB-Geo's ``"bilateral"`` glues nodes to the wall and over-brakes sliding under FLIP (see the README).
    ``courant`` scales the CFL limit dx / c_p unless ``dt`` is given; an explicit ``dt`` must divide ``frame_dt``
    (frame_dt / n) and is never changed (``time_step``).
    """

    cell_size: float = 0.025
    domain: tuple[float, float] = (1.0, 1.0)
    shape: str = "linear"
    transfer: str = "flip"
    scheme: str = "usf"
    flip_ratio: float = 1.0
    damping: float = 0.05
    wall_friction: float = 0.4
    wall_contact: str = "unilateral"
    wall_normal_transfer: str = "pic"
    scene_time_step: str = "per_scene"
    courant: float = 0.5
    dt: float | None = None
    gravity: float = 9.81
    gravity_ramp: float = 0.0
    frame_dt: float = 0.0025
    num_frames: int = 400
    empty_node_mass_fraction: float = 1.0e-6
    max_cfl_velocity: float = 0.5
    device: str = "auto"

    def __post_init__(self) -> None:
        checks = (
            ("shape", self.shape in SHAPES, f"one of {sorted(SHAPES)}"),
            ("transfer", self.transfer in TRANSFERS, f"one of {list(TRANSFERS)}"),
            ("scheme", self.scheme in SCHEMES, f"one of {list(SCHEMES)}"),
            ("wall_contact", self.wall_contact in CONTACTS, f"one of {sorted(CONTACTS)}"),
            ("wall_normal_transfer", self.wall_normal_transfer in WALL_NORMAL_TRANSFERS,
             f"one of {list(WALL_NORMAL_TRANSFERS)}"),
            ("scene_time_step", self.scene_time_step in SCENE_TIME_STEPS, f"one of {list(SCENE_TIME_STEPS)}"),
            ("cell_size", self.cell_size > 0.0, "> 0 m"),
            ("flip_ratio", 0.0 <= self.flip_ratio <= 1.0, "[0, 1]"),
            ("damping", 0.0 <= self.damping < 1.0, "[0, 1)"),
            ("wall_friction", self.wall_friction >= 0.0, ">= 0"),
            ("courant", 0.0 < self.courant <= 1.0, "(0, 1]"),
            ("dt", self.dt is None or self.dt > 0.0, "> 0 s or null (from courant)"),
            ("gravity", self.gravity >= 0.0, ">= 0 m/s^2"),
            ("gravity_ramp", self.gravity_ramp >= 0.0, ">= 0 s"),
            ("frame_dt", self.frame_dt > 0.0, "> 0 s"),
            ("num_frames", int(self.num_frames) >= 1, ">= 1"),
            ("empty_node_mass_fraction", 0.0 <= self.empty_node_mass_fraction < 1.0, "[0, 1)"),
            ("max_cfl_velocity", 0.0 < self.max_cfl_velocity <= 1.0, "(0, 1] cells per step"),
        )
        check_ranges("mpm", self, checks)
        lx, ly = self.domain
        for name, length in (("domain[0]", lx), ("domain[1]", ly)):
            cells = length / self.cell_size
            if length <= 0 or abs(cells - round(cells)) > 1e-6:
                raise ValueError(f"mpm.{name}={length!r} must be a positive multiple of cell_size={self.cell_size}")

    def time_step(self, materials: Sequence[MohrCoulomb]) -> tuple[float, int]:
        """(dt, steps per frame): dt divides frame_dt and stays under the CFL limit of every material.

        ``dt=None``: courant x the limit, rounded down to divide frame_dt. An explicit ``dt`` is never changed: one
        above the limit, or one that does not divide frame_dt, is an error naming the nearest allowed values.
        """
        limit = min(cfl_time_step(self.cell_size, m) for m in materials)
        if self.dt is None:
            steps = max(1, math.ceil(self.frame_dt / (self.courant * limit) - 1e-9))
            return self.frame_dt / steps, steps
        if self.dt > limit:
            raise ValueError(
                f"mpm.dt={self.dt:.4g} s is above the CFL limit dx/c_p = {limit:.4g} s "
                f"(cell {self.cell_size} m, fastest material c_p = {self.cell_size / limit:.4g} m/s)"
            )
        ratio = self.frame_dt / self.dt
        steps = round(ratio)
        if steps < 1 or abs(ratio - steps) > 1e-9 * ratio:
            # The nearest divisors frame_dt / n on either side that stay under the limit (the smaller one always:
            # it is below dt).
            nearest = [(self.frame_dt / n, n) for n in sorted({max(1, math.floor(ratio)), math.ceil(ratio)})
                       if self.frame_dt / n <= limit]  # fmt: skip
            options = " or ".join(f"{value:.6g} s ({n} steps per frame)" for value, n in reversed(nearest))
            raise ValueError(
                f"mpm.dt={self.dt:.6g} s does not divide mpm.frame_dt={self.frame_dt:.6g} s ({ratio:.4g} steps per "
                f"frame), and an explicit dt is never changed; allowed: frame_dt / n under the CFL limit "
                f"{limit:.4g} s, nearest {options}; or mpm.dt=null (courant x the limit, rounded down to divide "
                f"the frame)"
            )
        return float(self.dt), steps

    def as_dict(self) -> dict:
        record = asdict(self)
        record["domain"] = list(self.domain)
        return record


class MPMSolver:
    """Explicit MPM for one or several column scenes stepped together (one kernel launch covers all)."""

    def __init__(
        self,
        scenes: Sequence[ColumnScene],
        materials: Sequence[MohrCoulomb],
        config: SolverConfig | None = None,
    ):
        if len(scenes) == 0 or len(scenes) != len(materials):
            raise ValueError(f"need one material per scene; got {len(scenes)} scenes, {len(materials)} materials")
        self.config = config = config or SolverConfig()
        for scene in scenes:
            if abs(scene.cell_size - config.cell_size) > 1e-12 or tuple(scene.domain) != tuple(config.domain):
                raise ValueError(
                    f"scene cell_size/domain ({scene.cell_size}, {scene.domain}) differ from the solver's "
                    f"({config.cell_size}, {config.domain})"
                )
        init_warp()
        self.device = resolve_device(config.device)
        self.scenes = list(scenes)
        self.materials = list(materials)
        if config.scene_time_step == "shared":
            steps = [config.time_step(self.materials)] * len(self.materials)
        else:
            steps = [config.time_step([m]) for m in self.materials]
        self.scene_dt = np.array([dt for dt, _ in steps], dtype=np.float64)
        self.scene_steps = np.array([n for _, n in steps], dtype=np.int64)
        self.initial_scene_dt = self.scene_dt.copy()
        self.scene_dt_changes = np.zeros(len(self.scenes), dtype=np.int64)

        positions = [s.positions() for s in self.scenes]
        self.counts = [len(p) for p in positions]
        self.offsets = np.concatenate([[0], np.cumsum(self.counts)])
        x = np.concatenate(positions).astype(np.float32)
        scene_of = np.repeat(np.arange(len(self.scenes)), self.counts).astype(np.int32)
        vol = np.concatenate([np.full(n, s.particle_volume) for s, n in zip(self.scenes, self.counts)])
        rho = np.concatenate([np.full(n, m.density) for m, n in zip(self.materials, self.counts)])
        self.num_particles = len(x)
        self.particle_mass = (vol * rho).astype(np.float32)
        # P-wave modulus K + 4G/3 per particle: with the current density it gives the current CFL limit.
        self._p_modulus = np.concatenate(
            [np.full(n, m.bulk_modulus + 4.0 * m.shear_modulus / 3.0) for m, n in zip(self.materials, self.counts)]
        )

        lx, ly = config.domain
        self.grid = K.GridSpec()
        self.grid.dx = config.cell_size
        self.grid.inv_dx = 1.0 / config.cell_size
        self.grid.pad = GHOST_LAYERS
        self.grid.nx = int(round(lx / config.cell_size)) + 1 + 2 * GHOST_LAYERS
        self.grid.ny = int(round(ly / config.cell_size)) + 1 + 2 * GHOST_LAYERS
        self.grid.length_x = lx
        self.grid.length_y = ly
        self.grid.mass_threshold = float(config.empty_node_mass_fraction * self.particle_mass.min())
        num_nodes = self.grid.nx * self.grid.ny * len(self.scenes)

        d = self.device
        self.x = wp.array(x, dtype=wp.vec2, device=d)
        self.v = wp.zeros(self.num_particles, dtype=wp.vec2, device=d)
        self.affine = wp.zeros(self.num_particles, dtype=wp.mat22, device=d)
        self.stress = wp.zeros(self.num_particles, dtype=wp.vec4, device=d)
        self.volume = wp.array(vol.astype(np.float32), dtype=float, device=d)
        self.mass = wp.array(self.particle_mass, dtype=float, device=d)
        self.scene_of = wp.array(scene_of, dtype=int, device=d)
        self.params = wp.array([self._scene_params(m) for m in self.materials], dtype=K.SceneParams, device=d)
        self.grid_m = wp.zeros(num_nodes, dtype=float, device=d)
        self.grid_mv = wp.zeros(num_nodes, dtype=wp.vec2, device=d)
        self.grid_f = wp.zeros(num_nodes, dtype=wp.vec2, device=d)
        self.grid_v_old = wp.zeros(num_nodes, dtype=wp.vec2, device=d)
        self.grid_v = wp.zeros(num_nodes, dtype=wp.vec2, device=d)
        self.bad = wp.array([self.num_particles], dtype=int, device=d)
        # Return-mapping apex fallbacks (no admissible active set) per scene, point-steps since the start.
        self.fallbacks = wp.zeros(len(self.scenes), dtype=int, device=d)
        self.dt_arr = wp.array(self.scene_dt.astype(np.float32), dtype=float, device=d)
        self.steps_arr = wp.array(self.scene_steps.astype(np.int32), dtype=int, device=d)
        self.step_count = 0
        self._substep = 0  # the step within the current frame
        self.frame_time = 0.0  # the time at the start of the current frame
        # On the CPU the flag is a zero-copy read, so a failure is pinned to its step; a GPU checks per frame.
        self._check_every_step = self.device == "cpu"
        self._record_launches(num_nodes)
        self._update_substep_flag()

    # ------------------------------------------------------------------ time steps (per scene)
    @property
    def dt(self) -> float:
        """The smallest time step of the scenes (the only one, for a single scene)."""
        return float(self.scene_dt.min())

    @property
    def steps_per_frame(self) -> int:
        """Steps of one frame: the most any scene takes (a scene with fewer waits out the rest)."""
        return int(self.scene_steps.max())

    @property
    def initial_dt(self) -> float:
        return float(self.initial_scene_dt.min())

    @property
    def dt_changes(self) -> int:
        return int(self.scene_dt_changes.sum())

    @property
    def time(self) -> float:
        """Simulated time of the slowest-stepping scene (exact for one scene)."""
        return self.frame_time + self._substep * self.dt

    def _scene_params(self, m: MohrCoulomb) -> K.SceneParams:
        p = K.SceneParams()
        phi = math.radians(m.friction_angle)
        p.sin_phi = math.sin(phi)
        p.sin_psi = math.sin(math.radians(m.dilatancy_angle))
        p.k_mc = 2.0 * m.cohesion * math.cos(phi)
        p.tension = m.effective_tension_cutoff
        p.lam = m.lame_lambda
        p.shear = m.shear_modulus
        p.gravity = wp.vec2(0.0, -self.config.gravity)
        return p

    def _record_launches(self, num_nodes: int) -> None:
        """Pack kernel arguments once; each step then only replays the launches (Python cost per step ~us)."""
        c, d, n = self.config, self.device, self.num_particles
        usf = int(c.scheme == "usf")
        PK = K.particle_kernels(SHAPES[c.shape])  # noqa: N806
        particles = [self.grid, self.params, self.scene_of]
        grid = [self.grid_m, self.grid_mv, self.grid_f, self.grid_v_old, self.grid_v]
        steps = [self.dt_arr, self.steps_arr, 0]  # per-scene dt and steps per frame, the substep
        self._p2g = wp.launch(
            PK.p2g, dim=n, device=d, record_cmd=True,
            inputs=[*particles, self.x, self.v, self.affine, self.stress, self.volume, self.mass, *steps, 0.0,
                    c.gravity_ramp, 1 - usf, self.grid_m, self.grid_mv, self.grid_f],
        )  # fmt: skip
        self._grid = wp.launch(
            K.grid_update, dim=num_nodes, device=d, record_cmd=True,
            inputs=[self.grid, 1.0, *steps, c.damping, c.wall_friction, CONTACTS[c.wall_contact], *grid],
        )  # fmt: skip
        self._g2p = wp.launch(
            PK.g2p, dim=n, device=d, record_cmd=True,
            inputs=[*particles, *steps, c.flip_ratio, int(c.transfer == "apic"), int(c.wall_normal_transfer == "pic"),
                    1 - usf, self.grid_v_old,
                    self.grid_v, self.x, self.v, self.affine, self.stress, self.volume, self.bad, self.fallbacks],
        )  # fmt: skip
        self._usf = []
        if usf:
            # Nodal velocity from momentum with the wall constraints (a grid update with dt = 0), then the
            # stress update and the internal + gravity forces it makes.
            self._usf = [
                wp.launch(
                    K.grid_update, dim=num_nodes, device=d, record_cmd=True,
                    inputs=[self.grid, 0.0, *steps, 0.0, 0.0, CONTACTS[c.wall_contact], *grid],
                ),
                wp.launch(
                    PK.stress_and_force, dim=n, device=d, record_cmd=True,
                    inputs=[*particles, *steps, 0.0, c.gravity_ramp, self.grid_v, self.x, self.stress, self.volume,
                            self.mass, self.grid_f, self.fallbacks],
                ),
            ]  # fmt: skip
        self._launches = [self._p2g, *self._usf, self._grid, self._g2p]
        self._ramped = [self._p2g, *self._usf[1:]]  # the launches that apply gravity

    # ------------------------------------------------------------------ stepping
    def step(self) -> None:
        """One step of the frame: every scene with steps left in it advances by its own dt, the others wait.

        With all scenes on the same number of steps (one scene, or ``scene_time_step="shared"``) every scene is
        active at any substep, so the substep is only passed on when the kernels need it (~us per launch)."""
        k = self._substep
        if k == 0 and self.config.gravity_ramp > 0.0:
            for launch in self._ramped:
                launch.set_param_by_name("frame_time", self.frame_time)
        if self._substep_matters:
            for launch in self._launches:
                launch.set_param_by_name("substep", k)
        self.grid_m.zero_()
        self.grid_mv.zero_()
        self.grid_f.zero_()
        self._p2g.launch()
        for launch in self._usf:
            launch.launch()
        self._grid.launch()
        self._g2p.launch()
        self.step_count += 1
        self._substep += 1
        if self._substep >= self.steps_per_frame:
            self._substep = 0
            self.frame_time += self.config.frame_dt

    def _update_substep_flag(self) -> None:
        """Whether the kernels need the substep (a ramp, or scenes on different step counts): decided when the
        steps change, not on every step (the hot path)."""
        self._substep_matters = self.config.gravity_ramp > 0.0 or bool(self.scene_steps.min() != self.scene_steps.max())

    def positions(self) -> np.ndarray:
        return self.x.numpy().copy()

    def velocities(self) -> np.ndarray:
        return self.v.numpy().copy()

    def stresses(self) -> np.ndarray:
        """Particle stresses [N, 4] = (sxx, syy, sxy, szz), tension positive."""
        return self.stress.numpy().copy()

    def _check_particles(self, frame: int, frames: list[np.ndarray], steps: str) -> None:
        bad = int(self.bad.numpy()[0])
        if bad < self.num_particles:
            scene = int(np.searchsorted(self.offsets, bad, side="right") - 1)
            raise SimulationError(
                f"particle {bad} (scene {scene}) became NaN or left the box [0, {self.config.domain[0]}] x "
                f"[0, {self.config.domain[1]}] {steps} (frame {frame}); position {self.x.numpy()[bad].tolist()}",
                frames,
            )

    def _check(self, frame: int, frames: list[np.ndarray]) -> None:
        first = self.step_count - self.steps_per_frame + 1
        self._check_particles(frame, frames, f"during steps {first}..{self.step_count}")
        speed = np.sqrt((self.v.numpy() ** 2).sum(axis=1))
        vmax = np.maximum.reduceat(speed, self.offsets[:-1])
        cells = vmax * self.scene_dt
        if (cells > self.config.max_cfl_velocity * self.config.cell_size).any():
            s = int(np.argmax(cells))
            raise SimulationError(
                f"particle speed {vmax[s]:.3g} m/s moves more than {self.config.max_cfl_velocity} cells per step "
                f"(dt={self.scene_dt[s]:.3g} s, scene {s}) at step {self.step_count} (frame {frame}); lower "
                f"mpm.courant",
                frames,
            )

    def cfl_limits(self) -> np.ndarray:
        """Per scene: dx / max(c_p + |v|) over its points (see ``cfl_limit``)."""
        c_p = np.sqrt(self._p_modulus * self.volume.numpy() / self.particle_mass)
        speed = c_p + np.sqrt((self.v.numpy() ** 2).sum(axis=1))
        return self.config.cell_size / np.maximum.reduceat(speed, self.offsets[:-1])

    def cfl_limit(self) -> float:
        """dx / max(c_p + |v|), with c_p = sqrt((K + 4G/3) / rho) at each point's current density.

        Loosened points set the limit: with psi > 0 the bulk dilates without bound (no critical state) and runs
        blow up unless dt follows; a quantile instead of the maximum was tried and is not safe (phi 60 / psi 30
        diverged at the 0.9 quantile). With psi = 0, tension-cutoff opening at free surfaces lowers the limit
        too (dt 3.1e-4 -> 1.1e-4 s in a phi = 30 collapse), which costs time, not accuracy.
        """
        return float(self.cfl_limits().min())

    def _adapt_time_step(self, frame: int, frames: list[np.ndarray]) -> None:
        """Keep each scene's dt under courant x its current CFL limit (shrinking it frame by frame when needed;
        ``scene_time_step="shared"``: one dt for all, under the smallest limit).

        An explicit ``mpm.dt`` is never changed: a breach of the limit is then an error.
        """
        limits = self.cfl_limits()
        if self.config.dt is not None:
            if (self.scene_dt > limits).any():
                s = int(np.argmin(limits - self.scene_dt))
                raise SimulationError(
                    f"at frame {frame} (step {self.step_count}) the CFL limit has fallen to {limits[s]:.4g} s "
                    f"(scene {s}), below mpm.dt={self.scene_dt[s]:.4g} s (dilatancy lowers the density; fast flow "
                    f"adds |v|); set mpm.dt=null to let the solver adapt it",
                    frames,
                )
            return
        if self.config.scene_time_step == "shared":
            limits = np.full_like(limits, limits.min())
        needed = np.ceil(self.config.frame_dt / (self.config.courant * limits) - 1e-9).astype(np.int64)
        grow = needed > self.scene_steps
        if grow.any():
            self.scene_steps = np.where(grow, needed, self.scene_steps)
            self.scene_dt = np.where(grow, self.config.frame_dt / self.scene_steps, self.scene_dt)
            self.scene_dt_changes += grow
            self.dt_arr.assign(self.scene_dt.astype(np.float32))
            self.steps_arr.assign(self.scene_steps.astype(np.int32))
            self._update_substep_flag()

    def run(self, num_frames: int | None = None, progress: bool = False, desc: str = "mpm") -> np.ndarray:
        """Step until ``num_frames`` frames after the initial one; returns positions [T + 1, N_total, 2]."""
        num_frames = int(self.config.num_frames if num_frames is None else num_frames)
        frames = [self.positions()]
        for frame in tqdm(range(1, num_frames + 1), desc=desc, disable=not progress, unit="frame"):
            self._adapt_time_step(frame, frames)
            for _ in range(self.steps_per_frame):
                self.step()
                if self._check_every_step:
                    self._check_particles(frame, frames, f"at step {self.step_count}")
            self._check(frame, frames)
            frames.append(self.positions())
        counts = self.return_mapping_fallbacks()
        if counts.any():
            log.warning("MPM return mapping: no admissible active set in %d point-steps (per scene: %s), each put at "
                        "the apex (hydrostatic stress = the tension cutoff); recorded as return_mapping_fallbacks in "
                        "each trajectory's scene", int(counts.sum()), counts.tolist())  # fmt: skip
        return np.stack(frames)

    def return_mapping_fallbacks(self) -> np.ndarray:
        """Per scene: the point-steps whose return mapping found no admissible active set (the apex fallback)."""
        return self.fallbacks.numpy().astype(np.int64)

    def trajectories(self, frames: np.ndarray, names: Sequence[str]) -> list[Trajectory]:
        """Split the batched frames into one Trajectory per scene."""
        out = []
        fallbacks = self.return_mapping_fallbacks()
        for k, (scene, material, name) in enumerate(zip(self.scenes, self.materials, names)):
            sl = slice(self.offsets[k], self.offsets[k + 1])
            attrs = scene.attributes() | {
                "g": self.config.gravity,
                "frame_dt": self.config.frame_dt,
                "dt": float(self.initial_scene_dt[k]),
                "dt_final": float(self.scene_dt[k]),
                "steps_per_frame": int(self.scene_steps[k]),
                "shape": self.config.shape,
                "transfer": self.config.transfer,
                "damping": self.config.damping,
                "wall_friction": self.config.wall_friction,
                "return_mapping_fallbacks": int(fallbacks[k]),
            }
            out.append(
                Trajectory(
                    name=name,
                    positions=frames[:, sl],
                    particle_type=np.full(self.counts[k], SAND_TYPE),
                    material=material.as_dict(),
                    scene=attrs,
                )
            )
        return out


def simulate(
    scenes: Sequence[ColumnScene],
    materials: Sequence[MohrCoulomb],
    config: SolverConfig | None = None,
    names: Sequence[str] | None = None,
    progress: bool = False,
) -> list[Trajectory]:
    """Run a batch of scenes for ``config.num_frames`` frames and return one Trajectory per scene."""
    solver = MPMSolver(scenes, materials, config)
    frames = solver.run(progress=progress)
    names = names or [f"traj_{k:05d}" for k in range(len(scenes))]
    return solver.trajectories(frames, names)
