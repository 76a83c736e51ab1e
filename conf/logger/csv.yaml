csv:
  _target_: lightning.pytorch.loggers.CSVLogger
  save_dir: ${paths.output_dir}
  name: csv
  # version_0, then version_1 for a resumed run (a fixed version would delete the killed run's metrics.csv).
  version: null
  # Written to disk as often as last.ckpt, so a killed run's curve survives up to its last checkpoint.
  flush_logs_every_n_steps: ${scale.train.checkpoint_every_n_steps}
