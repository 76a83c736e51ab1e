"""Pictures of granular-flow trajectories: speed-coloured snapshot grids (PNG) and animations (GIF/MP4)."""

from matgns.viz.render import (
    ANIMATION_SUFFIXES,
    DEFAULT_TIMES,
    animate,
    default_times,
    frame_times,
    material_label,
    nearest_frames,
    particle_speeds,
    snapshot_grid,
)

__all__ = [
    "ANIMATION_SUFFIXES",
    "DEFAULT_TIMES",
    "animate",
    "default_times",
    "frame_times",
    "material_label",
    "nearest_frames",
    "particle_speeds",
    "snapshot_grid",
]
