# @package _global_
# A seconds-long end-to-end run: two short trajectories per split. `python generate.py experiment=smoke`
mpm:
  num_frames: 20
data:
  name: smoke
  splits:
    train: {per_value: 2}
    valid: {per_value: 1}
    test: {per_value: 1}
workers: 1
# A smoke run lasts seconds: compiling (~10 s) would dominate it, and it checks the plumbing, not bf16 numerics.
scale:
  precision: 32-true
  compile: false
  frame_dt: 0.0025  # the reference frame interval: 20 frames = 0.05 s, all inside the early window (tests rely on it)
