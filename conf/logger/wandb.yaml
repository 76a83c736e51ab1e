# Offline unless you set logger.wandb.offline=false and wandb has credentials (WANDB_API_KEY, or the netrc
# login of `wandb login`); without them it stays offline with a warning. The decision is logged at start-up.
wandb:
  _target_: lightning.pytorch.loggers.WandbLogger
  save_dir: ${paths.output_dir}
  project: matgns
  job_type: train   # evaluate.py / analyze.py / invert.py log as job_type evaluate / analyze / invert
  # null: the multirun's or study preset's group (matgns.tasks.tracking), named after it; set to choose
  group: null
  # null: the point's overrides in a multirun (ablation.layers=2), else task-data-scale; set to choose
  name: null
  offline: true
  # null: one id per run folder (matgns.workflows.training.wandb_run_id), resumed with the run
  id: null
  log_model: false
  # plus method:, data:, scale:, material: and (fine-tuning) layers: tags (matgns.tasks.tracking.run_tags)
  tags:
    - ${task_name}
