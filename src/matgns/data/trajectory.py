"""The in-memory record of one simulated trajectory, shared by the generator, the stores and the viewers."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

# Particle-type ids of the reference GNS datasets (CB-Geo column collapse): sand 6, kinematic (walls) 3.
SAND_TYPE = 6
KINEMATIC_TYPE = 3

MATERIAL_KEYS = (
    "friction_angle",  # degrees
    "cohesion",  # Pa
    "density",  # kg/m^3
    "youngs_modulus",  # Pa
    "poisson_ratio",
    "tension_cutoff",  # Pa
    "dilatancy_angle",  # degrees
)


@dataclass
class Trajectory:
    """Positions of every particle at every saved frame, plus what produced them.

    ``positions`` is float32 [T, N, dim] in metres (frame 0 is the initial state); ``particle_type`` is
    int64 [N]; ``material`` holds the keys of ``MATERIAL_KEYS`` in SI units (angles in degrees);
    ``scene`` holds at least ``H0`` and ``L0`` (initial column height and width, m), ``g`` (m/s^2) and
    ``frame_dt`` (s between saved frames), plus anything else that describes the set-up (x0, seed, ...).
    """

    name: str
    positions: np.ndarray
    particle_type: np.ndarray
    material: dict[str, float] = field(default_factory=dict)
    scene: dict[str, float | int | str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.positions = np.asarray(self.positions, dtype=np.float32)
        self.particle_type = np.asarray(self.particle_type, dtype=np.int64)
        if self.positions.ndim != 3:
            raise ValueError(f"positions must be [T, N, dim]; got shape {self.positions.shape}")
        if self.particle_type.shape != (self.positions.shape[1],):
            raise ValueError(
                f"particle_type must be [N] with N={self.positions.shape[1]}; got {self.particle_type.shape}"
            )

    @property
    def num_frames(self) -> int:
        return int(self.positions.shape[0])

    @property
    def num_particles(self) -> int:
        return int(self.positions.shape[1])

    @property
    def dim(self) -> int:
        return int(self.positions.shape[2])

    @property
    def tau_c(self) -> float:
        """Characteristic collapse time sqrt(H0 / g) used by the physics-guided data windows."""
        return float(np.sqrt(float(self.scene["H0"]) / float(self.scene["g"])))
