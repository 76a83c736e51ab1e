# @package _global_
# Overfit two batches (a check that the model can learn at all).
trainer:
  overfit_batches: 2
  max_steps: 300
  val_check_interval: 100
