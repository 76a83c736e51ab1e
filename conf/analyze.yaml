# @package _global_
# Primary config of `python analyze.py analysis=<name>`: analyses of trained checkpoints (results in the run folder).
defaults:
  - _self_
  - paths: default
  - hydra: default
  - analysis: sensitivity

task_name: analyze
# analysis=collect: the multirun folder to tabulate (a path, or `last`).
sweep_dir: last
