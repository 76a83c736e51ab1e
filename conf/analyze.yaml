# @package _global_
# Primary config of `python analyze.py analysis=<name>`: analyses of trained checkpoints (results in the run folder).
defaults:
  - _self_
  - paths: default
  - hydra: default
  - runtime: default       # process settings (the allocator): matgns.runtime
  - mpm: default
  - scale: cpu
  - data: friction
  - analysis: sensitivity
  - optional experiment: null

task_name: analyze
dataset_dir: ${paths.data_dir}/${data.name}_${scale.name}
material: null          # analysis=materials / film_pca: only these values of the varied material key
seed: 0
progress: true
# analysis=collect: the multirun folder to tabulate (a path, or `last`).
sweep_dir: last
# This run in wandb (job_type = the task): its numbers, per-trajectory tables, figures and GIFs, in the project of
# the trainings; offline (`wandb sync` uploads later) unless offline=false and wandb has credentials.
wandb:
  enabled: true
  project: matgns
  offline: true
  group: null   # null: the multirun or study preset it belongs to (matgns.tasks.tracking)
