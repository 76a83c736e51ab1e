"""2D plane-strain explicit Material Point Method for granular column collapse (Warp kernels, CPU or CUDA)."""

from matgns.mpm.material import MohrCoulomb, cfl_time_step

__all__ = ["MohrCoulomb", "cfl_time_step"]
