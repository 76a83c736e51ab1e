# Per-material comparison of methods on the test trajectories of the data preset (the paper's friction and
# cohesion figures): python analyze.py analysis=materials data=friction analysis.study_dir=outputs/studies/paper_friction_cpu
# or with explicit checkpoints: analysis.methods='{pretrained: pretrain:best, FiLM: film:best,
#   fine-tuned: {40: outputs/finetune/runs/<time>}}'  (task:best | task:last | a run folder | a .ckpt;
#   a {material: checkpoint} map for per-material models; a list [run_seed0, run_seed1, run_seed2] wherever a
#   checkpoint goes: one per training seed, summarised with bootstrap intervals over seeds and columns).
name: materials
methods: null
study_dir: null
# In a study folder, the point that gives each method ({prefix}: the preset's point_prefix, {m}: the material).
study_methods:
  pretrained: pretrain
  fine-tuned: finetune_l1_{prefix}{m}
  FiLM: film
  baseline: baseline
# The seeds of a replicated study: a study_methods pattern with {seed} gives one checkpoint per seed (a list)
seeds: []
# analyse only these labels of the methods (null: all): a part of a long analysis, run on its own
only: null
split: test
per_material: 3          # test trajectories per material (null: all 15; 3 keeps a cpu-scale run to minutes)
max_frames: null         # truncate rollouts (null: whole trajectories)
one_step_frames: 16      # frames of the one-step error per trajectory (null: every frame, the paper's test loss)
horizon: 100             # rollout_mse_first: the MSE over the first steps every compared rollout must reach
qualitative_material: null   # the trajectory of the qualitative figure (null: the first extrapolated one)
times: [0.5, 1.0, 2.0, 3.0]  # t / tau_c of its panels
# true: predicted positions clamped into the box each step (evaluate.py's wall_projection), so rollouts that push
# particles through a wall are compared over the whole trajectory instead of stopping there
wall_projection: false
# the naive simulators (frozen: nothing moves; constant velocity: each particle keeps its last velocity) rolled out
# beside the methods, so an error that rewards predicting no motion shows
naive_baselines: true
