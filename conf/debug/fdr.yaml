# @package _global_
# One training and one validation batch, no checkpoints written (lightning-hydra-template `debug=fdr`).
trainer:
  fast_dev_run: true
logger: {}
callbacks:
  rollout_media: null
