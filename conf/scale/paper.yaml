# The paper's resolution: 4 x 4 material points per cell (25,600 points/m^2, ~2.3K particles per 0.3 m column).
name: paper
particles_per_cell: 4
connectivity_radius: 0.020
# The reference frames: 0.0025 s apart, 400 per 1 s trajectory (mpm.frame_dt, mpm.num_frames).
frame_dt: 0.0025
num_frames: 400
pretrain_columns: 26   # training columns of data=pretrain, as the paper's pretraining set
# The reference numerics: float32, eager (on this CPU bf16 + compile train 5x faster; README "Training speed").
precision: 32-true      # trainer.precision
compile: false          # model.compile
# GNS sizes and the training budget at this scale (model/gns.yaml and trainer/default.yaml read them).
model:
  latent_dim: 128
  num_message_passing: 10
  noise_std: 6.7e-4
  boundary_range: null   # wall features vary over R (the reference); see model.net.boundary_range
train:
  batch_size: 2
  pushforward: 0.0      # model.pushforward.probability
  mirror: 0.0           # model.mirror (share of training samples reflected left-right)
  lr: 1.0e-4
  decay_steps: 5.0e6
  max_steps: 2000000
  adapt_batch_size: 2
  adapt_max_steps: 100000  # fine-tuning and FiLM (the paper: 25 epochs against 780 for pretraining)
  val_check_interval: 10000
  checkpoint_every_n_steps: 2000
  rollout_steps: 300
  num_workers: 4
