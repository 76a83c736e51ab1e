# The paper's multi-task baseline: the same GNS with the material (the data preset's material_keys) appended to
# every node's input, trained from scratch in two stages from one command: first on the pretraining material
# (phi = 30 deg) until validation stops improving or `stage1.max_steps`, then on all source materials of `data`.
defaults:
  - gns
  - /data@stage1.data: pretrain
method: baseline
stage1:
  max_steps: ${scale.train.max_steps}
  patience: 3            # validations without improvement of val/rollout_mse before stage 2 starts
  min_delta: 0.0
