model_checkpoint:
  _target_: lightning.pytorch.callbacks.ModelCheckpoint
  dirpath: ${paths.output_dir}/checkpoints
  filename: "best-{step}"
  # the fewest validation rollouts leaving the box, then the lowest rollout MSE (matgns.lit.module.checkpoint_score;
  # val/rollout_mse alone chose a model that kept 0 of 12 test rollouts inside the box: docs/gns.md)
  monitor: val/checkpoint_score
  mode: min
  save_top_k: 1
  save_last: true
  auto_insert_metric_name: false
  enable_version_counter: false   # one last.ckpt, shared with resume_checkpoint below
# last.ckpt every n steps between validations too, so a killed run loses at most n steps (ckpt_path=last resumes,
# as does rerunning in the same run folder).
resume_checkpoint:
  _target_: lightning.pytorch.callbacks.ModelCheckpoint
  dirpath: ${paths.output_dir}/checkpoints
  every_n_train_steps: ${scale.train.checkpoint_every_n_steps}
  save_top_k: 0
  save_last: true
  enable_version_counter: false
lr_monitor:
  _target_: lightning.pytorch.callbacks.LearningRateMonitor
  logging_interval: step
rollout_media:
  _target_: matgns.workflows.callbacks.RolloutMedia
  every_n_validations: 2
  dirpath: ${paths.output_dir}/media
# Parameter-update magnitudes from the start of the fit (pretrained weights for fine-tuning), logged every n
# steps: `callbacks.update_magnitude.every_n_steps=100` (0: off).
update_magnitude:
  _target_: matgns.workflows.callbacks.UpdateMagnitude
  every_n_steps: 0
  share: 0.85
