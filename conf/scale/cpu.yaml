# Scaled reproduction for CPUs: 2 x 2 material points per cell (a quarter of the paper's points), same physics.
name: cpu
particles_per_cell: 2
# 1.8 point spacings (0.0125 m): the 8 nearest lattice neighbours plus self, clear of the 2-spacing shell where
# float rounding would flip 4 more neighbours in and out.
connectivity_radius: 0.0225
# Frame stride 4: frames 0.01 s apart (4 reference frames), 100 per 1 s trajectory (mpm.frame_dt, mpm.num_frames).
# One GNS step then carries 16x the reference per-step gravity (g dt^2 = 9.8e-4 m against 6.1e-5 m), above the
# training noise instead of below it, and a 1 s rollout is 95 steps instead of 395 (README "A usable cpu-scale
# GNS", benchmarks/pretrain_study.py). The MPM's own time step is unchanged (CFL); windows stay defined in time.
frame_dt: 0.01
num_frames: 100
# Training speed mode (README "Training speed", benchmarks/gns_speed.py): bfloat16 autocast (node encoder and
# decoder stay float32) and every interaction block under torch.compile: 2x the float32 concatenated block here.
# Rollouts (evaluate.py) stay float32 and eager: there bf16 and compile gain nothing at this size.
precision: bf16-mixed   # trainer.precision
compile: true           # model.compile
# GNS sizes and the training budget at this scale (model/gns.yaml and trainer/default.yaml read them).
model:
  latent_dim: 64
  num_message_passing: 10
  # The reference noise 6.7e-4 is ~2x this data's velocity std (3.5e-4) and 37x its acceleration std: at a CPU
  # budget the model then only learns to undo the noise and its rollouts barely move (measured: 4 mm of 157 mm
  # after 5,000 steps, rollout MSE 3.5e-4 = no better than freezing). 1e-4 moves (130 of 157 mm, 1.6e-4 at 1,500).
  noise_std: 1.0e-4
# Measured here: 145 ms per step of 2 samples (~900 particles, ~7 edges each), so 5,000 steps take ~13 min.
train:
  batch_size: 2
  pushforward: 0.0      # model.pushforward.probability
  lr: 1.0e-3
  decay_steps: 5000
  max_steps: 5000
  adapt_max_steps: 2000  # fine-tuning and FiLM start from a pretrained model (the paper: 25 vs 780 epochs)
  val_check_interval: 1000
  checkpoint_every_n_steps: 250   # ~40 s of training here; a 5 MB file
  rollout_steps: 100
  num_workers: 0        # loading is light; on 2 cores worker processes only compete with torch's threads
