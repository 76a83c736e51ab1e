# @package _global_
# Primary config of `python invert.py ckpt_path=... data=cohesion material=1125`: infer the material parameter of a
# target trajectory with a material-conditioned GNS (FiLM or baseline): Bayesian optimisation (the paper) and
# gradient descent through the differentiable rollout; writes inverse.json, inverse.md and plots into the run folder.
defaults:
  - _self_
  - paths: default
  - hydra: default
  - runtime: default       # process settings (the allocator): matgns.runtime
  - mpm: default
  - scale: cpu
  - data: cohesion
  - optional experiment: null

task_name: invert
# The forward model each trial value is scored with: gns (the checkpoint's conditioned GNS, the paper) | mpm (the
# MPM itself: the target's own scene rebuilt from the dataset plan and simulated at each trial value, the
# reference without surrogate error; `python invert.py forward=mpm data=cohesion material=1125 methods=[bo]`).
# forward=mpm reads no checkpoint (ckpt_path unused), allows only methods=[bo] (the MPM gives no gradient) and a
# dataset target (target_file=null); the landscape works (one simulation per point: landscape_points=0 to skip).
# The MPM runs on `device` (cpu reproduces a dataset generated on the CPU bit for bit).
forward: gns
mpm_forward:
  # solo: the target's scene alone, which reproduces the stored target bit for bit since every scene keeps its own
  # time step (mpm.scene_time_step=per_scene) | dataset: among its generation batch (batch_size x the cost; needed
  # only for data generated with mpm.scene_time_step=shared, where a launch shared one dt and a scene alone ended
  # up to 3.7 cm off its stored last frame)
  batch: solo
  batch_size: 4            # the generation's batch_size (generate.py batch_size, train.py generation.batch_size)
# A checkpoint path, a run folder, or `last` / `best` for the newest last.ckpt / best-*.ckpt of `ckpt_task`.
ckpt_path: best
ckpt_task: film          # film | baseline (the methods with a material input)
# The target: trajectory `target_index` of `split` among the trajectories with `material=` (e.g. material=1125,
# the preset's units), or a file (`target_file`: a matgns .h5 split or a reference / plain .npz).
dataset_dir: ${paths.data_dir}/${data.name}_${scale.name}
split: test
material: null
target_index: 0
target_file: null
allow_pickle: false      # reference .npz files store pickled tuples (see the README)
# The target as a measurement (m): Gaussian noise of this std added to its particles after the 6 input frames
# (seeded by `seed`). 0: the stored trajectory exactly. A target from another MPM time step: generate the preset
# again with e.g. `mpm.courant=0.25 dataset_dir=data/cohesion_cpu_courant0.25` and pass its test.h5 as target_file.
target_noise_std: 0.0
# Which of the checkpoint's material keys to invert (null: its only one; with several, the others are held at the
# target's true values). forward=mpm: one of data.material_keys (the others stay as the target's planned material).
parameter: null
# The search range in the preset's units: cohesion in Pa, friction angle in degrees. null: priors[<material key>].
prior: null
priors:
  cohesion: [500.0, 1375.0]       # the paper's prior (source 500..1250 Pa, extrapolated 1375 Pa)
  friction_angle: [17.5, 42.5]    # the friction study's test range
# mped (the paper's max pairwise distance over all pairs, ill-posed: see inverse.md) | max_paired_distance (the
# max over particle i against target particle i: 0 at agreement) | mean_distance | chamfer | runout_height
objective: mped
# Rollout steps after the 6 input frames; the objective compares frame 5 + horizon. null: the whole target.
horizon: null
methods: [bo, gradient]
seed: 0
bo:
  n_trials: 9              # the paper's budget
  startup_trials: 3        # random points before the GP (Optuna's default of 10 would be all random here)
  # Bayesian optimisations from seed, seed + 1, ... (each its own random initial design): the estimate is the median
  # of their estimates, each the best point its GP chose, reported apart from its initial design's best (issue 25)
  seeds: 5
gradient:
  optimizer: adam          # adam | lbfgs
  lr: null                 # null: adam 0.05, lbfgs 0.1 (steps in prior widths; L-BFGS: the first trial step)
  steps: 20                # evaluations (forward + backward rollouts)
  init: null               # starting value (preset's units); null: the prior's midpoint
  checkpoint: true         # torch.utils.checkpoint per rollout step: memory of one step instead of the horizon's
landscape_points: 15       # the objectives on an even grid of the prior (0: none)
device: cpu                # cpu | cuda | auto (forward=mpm: the MPM solver's device)
progress: true
# This run in wandb (job_type = the task): its numbers, per-trajectory tables, figures and GIFs, in the project of
# the trainings; offline (`wandb sync` uploads later) unless offline=false and wandb has credentials.
wandb:
  enabled: true
  project: matgns
  offline: true
  group: null   # null: the multirun or study preset it belongs to (matgns.tasks.tracking)
