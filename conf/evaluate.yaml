# @package _global_
# Primary config of `python evaluate.py ckpt_path=...`: roll out a trained GNS on a split and write metrics,
# rollouts, GIFs and runout / height plots into the run folder.
defaults:
  - _self_
  - paths: default
  - hydra: default
  - runtime: default       # process settings (the allocator): matgns.runtime
  - mpm: default
  - scale: cpu
  - data: pretrain
  - optional experiment: null

task_name: evaluate
# A checkpoint path, or `last` / `best` for the newest last.ckpt / best-*.ckpt of `ckpt_task`.
ckpt_path: last
# Where `last` / `best` look: the runs of this method (pretrain | finetune | film).
ckpt_task: pretrain
dataset_dir: ${paths.data_dir}/${data.name}_${scale.name}
split: test
material: null          # only these values of the varied material key (e.g. material=40); null: all
max_frames: null        # truncate trajectories (null: whole trajectories)
render_count: 2         # side-by-side GIFs (ground truth vs GNS) for the first trajectories
save_pkl: false         # also the reference rollout pickles (initial_positions, predicted_rollout, ...)
one_step_frames: 32      # evenly spaced frames of the one-step error (null: every frame)
# Clamp predicted positions into the box after every step (a wall the model did not learn). Off: a model that
# leaves the box is seen to; README "A usable cpu-scale GNS" reports both.
wall_projection: false
# 32, or bf16: bfloat16 autocast around the rollouts (one-step differences of 3-8 % on the cpu model; README
# "Numerics at the extremes")
precision: 32
allow_pickle: false
# This run in wandb (job_type = the task): its numbers, per-trajectory tables, figures and GIFs, in the project of
# the trainings; offline (`wandb sync` uploads later) unless offline=false and wandb has credentials.
wandb:
  enabled: true
  project: matgns
  offline: true
  group: null   # null: the multirun or study preset it belongs to (matgns.tasks.tracking)
