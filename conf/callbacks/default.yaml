model_checkpoint:
  _target_: lightning.pytorch.callbacks.ModelCheckpoint
  dirpath: ${paths.output_dir}/checkpoints
  filename: "best-{step}"
  monitor: val/rollout_mse
  mode: min
  save_top_k: 1
  save_last: true
  auto_insert_metric_name: false
lr_monitor:
  _target_: lightning.pytorch.callbacks.LearningRateMonitor
  logging_interval: step
rollout_media:
  _target_: matgns.callbacks.RolloutMedia
  every_n_validations: 2
  dirpath: ${paths.output_dir}/media
# Parameter-update magnitudes from the start of the fit (pretrained weights for fine-tuning), logged every n
# steps: `callbacks.update_magnitude.every_n_steps=100` (0: off).
update_magnitude:
  _target_: matgns.callbacks.UpdateMagnitude
  every_n_steps: 0
  share: 0.85
