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
