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
  # A pretraining checkpoint (shipped | best | last | a run folder | a .ckpt) that stands in for stage 1 instead of
  # training it: its network, with zero weight on the material input, predicts what it predicts at phi = 30 deg for
  # every material, as a stage 1 trained to convergence there may (a constant input, absorbed by a bias). null: train
  # stage 1 from scratch (the paper). The findings presets use the shipped model (README "The paper's findings").
  pretrained: null
