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
# Training columns of the pretraining preset (data=pretrain): 100, where the paper has 26; with 26 the rollouts left
# the box (README "A usable cpu-scale GNS"). Generating them takes about a minute here.
pretrain_columns: 100
# Training speed mode (README "Training speed", benchmarks/gns_speed.py), chosen per machine and logged: on a CPU
# with native bfloat16 (AMX / AVX-512 BF16) bf16 autocast (node encoder and decoder stay float32) and every
# interaction block under torch.compile, 2x the float32 concatenated block there; on any other CPU (bf16 emulated,
# 11x slower) and on GPUs float32, eager. Rollouts (evaluate.py) stay float32 and eager.
precision: auto         # trainer.precision: bf16-mixed with native bf16, else 32-true (tasks/builders.speed_mode)
compile: auto           # model.compile: true with native bf16, else false
# GNS sizes and the training budget at this scale (model/gns.yaml and trainer/default.yaml read them).
model:
  latent_dim: 64
  num_message_passing: 10
  # Noise 1e-4: at stride 4 it is 0.07 of this data's velocity std (1.5e-3) and 0.5-0.6 of its acceleration std
  # (1.6-2.2e-4). 3e-4 made the rollouts worse (README "A usable cpu-scale GNS": row s4_n3e-4); the reference 6.7e-4
  # at stride 1 drowned the signal (37x the acceleration std: the rollouts barely moved).
  noise_std: 1.0e-4
  boundary_range: null   # wall features vary over R (the reference); see model.net.boundary_range
# Measured here (benchmarks/pretrain_study.py): 0.28 s per step of 8 samples (~400 particles each), 1.65x the
# samples/s of 2 per step (0.115 s) and as many as 16 (0.54 s); 11,000 steps take ~55 min.
train:
  batch_size: 8
  pushforward: 0.0      # model.pushforward.probability (push-forward training: README "The GNS")
  mirror: 0.0           # model.mirror (share of training samples reflected left-right)
  lr: 1.0e-3
  decay_steps: 11000
  max_steps: 11000
  # Fine-tuning and FiLM start from a pretrained model: 1,500 steps of 2 graphs = 3,000 samples, 3.4 % of the
  # pretraining's 88,000 (the paper: 25 epochs against 780, 3.2 %). Measured, FiLM on data=cohesion from the shipped
  # model: 7.5 min, validation one-step error 0.119 against 0.110 for 2,000 steps of 8 (23.3 min).
  adapt_batch_size: 2    # model=finetune / film (loader.batch_size via model.batch_size)
  adapt_max_steps: 1500
  val_check_interval: 1000
  checkpoint_every_n_steps: 250   # ~70 s of training here; a 5 MB file
  rollout_steps: 100
  num_workers: 0        # loading is light; on 2 cores worker processes only compete with torch's threads
