# lightning.Trainer arguments (lightning-hydra-template layout).
_target_: lightning.pytorch.trainer.Trainer
default_root_dir: ${paths.output_dir}
accelerator: auto
devices: 1
max_steps: ${model.max_steps}   # per method: scale.train.max_steps (from scratch) or adapt_max_steps
max_epochs: -1
val_check_interval: ${scale.train.val_check_interval}
check_val_every_n_epoch: null
log_every_n_steps: 25
gradient_clip_val: null
deterministic: false
enable_progress_bar: ${progress}
num_sanity_val_steps: 0
# 32-true; bf16-mixed trains (and validates) under bfloat16 autocast, on CPU too (tests/test_stability.py).
precision: ${scale.precision}   # scale=cpu: bf16-mixed, scale=paper: 32-true
# Our samplers shard and resume the data themselves (matgns.data.sampling); Lightning must not replace them.
use_distributed_sampler: false
