# Scaled reproduction for CPUs: 2 x 2 material points per cell (a quarter of the paper's points), same physics.
name: cpu
particles_per_cell: 2
# 1.8 point spacings (0.0125 m): the 8 nearest lattice neighbours plus self, clear of the 2-spacing shell where
# float rounding would flip 4 more neighbours in and out.
connectivity_radius: 0.0225
# GNS sizes and the training budget at this scale (model/gns.yaml and trainer/default.yaml read them).
model:
  latent_dim: 64
  num_message_passing: 10
train:
  batch_size: 2
  lr: 1.0e-3
  decay_steps: 6000
  max_steps: 6000
  val_check_interval: 1000
  rollout_steps: 100
