# @package _global_
# Primary config of `python train.py`: pretrain a GNS on an MPM dataset (generated first if missing).
defaults:
  - _self_
  - paths: default
  - hydra: default
  - mpm: default
  - scale: cpu
  - data: pretrain
  - window: full
  - model: gns
  - trainer: default
  - logger: default        # csv + wandb (offline unless WANDB_API_KEY is set and logger.wandb.offline=false)
  - callbacks: default
  - debug: null            # fdr (fast_dev_run) | overfit | limit
  - optional experiment: null

task_name: train
seed: 42
# Resume: a path, or `last` for the newest last.ckpt of this task.
ckpt_path: null
dataset_dir: ${paths.data_dir}/${data.name}_${scale.name}
generate_if_missing: true
generation:            # used only when the dataset has to be generated first (see conf/generate.yaml)
  workers: 2
  batch_size: 4
progress: true
loader:
  batch_size: ${scale.train.batch_size}
  rollout_batch_size: 1
  num_workers: ${scale.train.num_workers}
  n_per_material: null
  rollout_max_frames: null
# Material features the model sees (the multi-task baseline); () for pretraining on one material.
material_keys: []
# After training: a rollout of the first validation trajectory must stay finite and inside the box.
final_check_steps: 100
