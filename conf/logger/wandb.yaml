# Offline unless you set logger.wandb.offline=false and wandb has credentials (WANDB_API_KEY, or the netrc
# login of `wandb login`); without them it stays offline with a warning. The decision is logged at start-up.
wandb:
  _target_: lightning.pytorch.loggers.WandbLogger
  save_dir: ${paths.output_dir}
  project: matgns
  name: ${task_name}-${data.name}-${scale.name}
  offline: true
  # null: one id per run folder (matgns.workflows.training.wandb_run_id), resumed with the run
  id: null
  log_model: false
  tags:
    - ${task_name}
    - ${data.name}
    - ${scale.name}
