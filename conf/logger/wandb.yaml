# Offline unless a key is configured (WANDB_API_KEY) and you set logger.wandb.offline=false; never needs network.
wandb:
  _target_: lightning.pytorch.loggers.WandbLogger
  save_dir: ${paths.output_dir}
  project: matgns
  name: ${task_name}-${data.name}-${scale.name}
  offline: true
  # null: one id per run folder (matgns.training.wandb_run_id), resumed with the run
  id: null
  log_model: false
  tags:
    - ${task_name}
    - ${data.name}
    - ${scale.name}
