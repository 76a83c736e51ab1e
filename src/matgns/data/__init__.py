"""Trajectory datasets: the in-memory record, HDF5 storage, statistics and the reference GNS format."""

from matgns.data.trajectory import KINEMATIC_TYPE, SAND_TYPE, Trajectory

__all__ = ["KINEMATIC_TYPE", "SAND_TYPE", "Trajectory"]
