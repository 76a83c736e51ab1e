# @package _global_
# A short, full-featured run: few steps, few validation batches.
trainer:
  max_steps: 20
  val_check_interval: 10
  limit_val_batches: 1
model:
  validation:
    rollout_steps: 10
