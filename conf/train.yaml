# @package _global_
# Primary config of `python train.py`: pretrain a GNS on an MPM dataset (generated first if missing).
defaults:
  - _self_
  - paths: default
  - hydra: default
  - runtime: default       # process settings (the allocator): matgns.runtime
  - mpm: default
  - scale: cpu
  - data: pretrain
  - window: full
  - model: gns
  - ablation: none         # layers: the paper's layer ablation (fine-tuning); implied by `ablation.*` without model=
  - trainer: default
  - logger: default        # csv + wandb (offline unless logger.wandb.offline=false and wandb has credentials)
  - callbacks: default
  - debug: null            # fdr (fast_dev_run) | overfit | limit
  - optional experiment: null
  - optional hparams_search: null   # Optuna studies: python train.py -m hparams_search=film_optuna

# Run folders per method: outputs/pretrain/..., outputs/finetune/..., outputs/film/...
task_name: ${model.method}
seed: 42
# Resume: a path, or `last` for the newest last.ckpt of this task.
ckpt_path: null
# A rerun in a run folder that already has checkpoints/last.ckpt (same hydra.run.dir, a retried sweep job) resumes it.
auto_resume: true
dataset_dir: ${paths.data_dir}/${data.name}_${scale.name}
generate_if_missing: true
generation:            # used only when the dataset has to be generated first (see conf/generate.yaml)
  workers: 2
  batch_size: 4
progress: true
loader:
  batch_size: ${model.batch_size}   # the method's: pretraining scale.train.batch_size, adapting adapt_batch_size
  rollout_batch_size: 1    # > 1: a batch of trajectories is cut to its shortest (a warning says so when they differ)
  num_workers: ${scale.train.num_workers}
  n_per_material: ${data.n_per_material}
  rollout_max_frames: null
  verify_checksums: true   # every trajectory's sha256 and finiteness, once when a split is opened
  allow_pickle: false      # reference-format .npz with pickled (object) arrays: refused unless true
# Train / validate on these values of the data preset's varied key only (`material=35`, `material=[20,40]`;
# friction_cohesion: `material=[[25,500]]`); null: all materials of the preset.
material: null
# Material parameters the model sees: kappa for FiLM (normalised tan phi or c), from the data preset.
material_keys: ${data.material_keys}
# The name of this run's point in a study (experiment=paper_*; set by the sweeper, names the job folder).
study_point: null
# After training: a rollout of the first validation trajectory must stay finite and inside the box (0: no check).
final_check_steps: 100
# A failed final check fails the run (an error, exit 1, after the checkpoints and summary are written);
# false: it is only recorded (train_summary.json final_rollout) and warned.
final_check_required: true
# The metric train.py returns to a sweeper (hparams_search=...): the checkpoint monitor by default. Required only
# when a sweeper reads it (Optuna); otherwise a metric that was not logged is a warning.
optimized_metric: val/checkpoint_score
