"""Mohr-Coulomb material with a Rankine tension cutoff, and the elastic wave speed that limits the time step."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

from matgns.data.trajectory import MATERIAL_KEYS
from matgns.validation import check_ranges


@dataclass(frozen=True)
class MohrCoulomb:
    """Elastic-perfectly-plastic Mohr-Coulomb material (plane strain), SI units, angles in degrees.

    Defaults are the reference CB-Geo column-collapse inputs. Young's modulus is 2 MPa: the paper's table says
    2 GPa, but the research group's own CB-Geo input files (which produced the data) use 2e6 Pa.
    """

    friction_angle: float = 30.0
    cohesion: float = 100.0
    density: float = 1800.0
    youngs_modulus: float = 2.0e6
    poisson_ratio: float = 0.3
    tension_cutoff: float = 50.0
    dilatancy_angle: float = 0.0

    def __post_init__(self) -> None:
        checks = (
            ("friction_angle", 0.0 <= self.friction_angle < 90.0, "[0, 90) degrees"),
            ("cohesion", self.cohesion >= 0.0, ">= 0 Pa"),
            ("density", self.density > 0.0, "> 0 kg/m^3"),
            ("youngs_modulus", self.youngs_modulus > 0.0, "> 0 Pa"),
            ("poisson_ratio", 0.0 < self.poisson_ratio < 0.5, "(0, 0.5)"),
            ("tension_cutoff", self.tension_cutoff >= 0.0, ">= 0 Pa"),
            ("dilatancy_angle", 0.0 <= self.dilatancy_angle <= self.friction_angle, "[0, friction_angle]"),
        )
        check_ranges("material", self, checks, finite=True)

    @property
    def shear_modulus(self) -> float:
        return self.youngs_modulus / (2.0 * (1.0 + self.poisson_ratio))

    @property
    def bulk_modulus(self) -> float:
        return self.youngs_modulus / (3.0 * (1.0 - 2.0 * self.poisson_ratio))

    @property
    def lame_lambda(self) -> float:
        return self.bulk_modulus - 2.0 * self.shear_modulus / 3.0

    @property
    def p_wave_speed(self) -> float:
        """c_p = sqrt((K + 4G/3) / rho): the fastest elastic wave, which sets the explicit CFL limit."""
        return math.sqrt((self.bulk_modulus + 4.0 * self.shear_modulus / 3.0) / self.density)

    @property
    def effective_tension_cutoff(self) -> float:
        """The cutoff can never exceed the Mohr-Coulomb apex c cot(phi); capping it keeps the apex return defined."""
        if self.friction_angle <= 0.0:
            return self.tension_cutoff
        return min(self.tension_cutoff, self.cohesion / math.tan(math.radians(self.friction_angle)))

    def as_dict(self) -> dict[str, float]:
        record = asdict(self)
        assert tuple(record) == MATERIAL_KEYS
        return {k: float(v) for k, v in record.items()}


def cfl_time_step(cell_size: float, material: MohrCoulomb) -> float:
    """The explicit stability limit dx / c_p (Courant number 1)."""
    return cell_size / material.p_wave_speed
