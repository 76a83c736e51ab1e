# @package _global_
# The paper's friction study (phi 20-40 deg sources, c = 0.1 kPa): per-angle fine-tuning of the first 1, 2 and 10 blocks,
# the fifth / last block alone and everything (sensitivity) at 40 deg, FiLM on block 1 (full and early window), baseline.
# Points are override lists, or products of choices under a name template (matgns.workflows.sweeps.expand_points).
# `python train.py -m experiment=paper_friction` runs every point below once (an Optuna study with the grid sampler,
# sqlite storage: rerun the same command after an interruption and only unfinished points run), each in
# outputs/studies/paper_friction_<scale>/<point>; `python analyze.py analysis=collect sweep_dir=outputs/studies/paper_friction_cpu`
# tabulates them. Fine-tuning and FiLM start from the study's own pretraining point (it runs first).
defaults:
  - override /hydra/sweeper: matgns_optuna

optimized_metric: val/checkpoint_score
# A point whose final check rollout leaves the box is a result, not a failed trial: the study's analysis rolls every
# model out on the test columns; the check is recorded in its train_summary.json (final_rollout) and warned.
final_check_required: false

hydra:
  sweep:
    dir: ${paths.log_dir}/studies/paper_friction_${scale.name}
    subdir: ${study_point}
  sweeper:
    study_name: paper_friction_${scale.name}
    n_trials: 1000          # the grid ends the study
    sampler:
      name: grid
    points:
      pretrain: ["model=gns", "data=pretrain"]
      # per-angle fine-tuning of the first blocks: one point per (material, depth), material slowest
      finetune_l{ablation.layers}_phi{material}:
        overrides: ["model=finetune", "data=friction", "model.pretrained=${hydra.sweep.dir}/pretrain"]
        product: {material: [20, 25, 35, 40], ablation.layers: [1, 2, 10]}
      # one block alone (0-based ids: the fifth and the last) at 40 deg
      finetune_b{ablation.blocks}_phi40:
        overrides: ["model=finetune", "data=friction", "material=40", "model.pretrained=${hydra.sweep.dir}/pretrain"]
        product: {ablation.blocks: [[4], [9]]}
      finetune_all_phi40: ["model=finetune", "data=friction", "material=40", "ablation.layers=10", "ablation.encoder=true", "ablation.decoder=true", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      finetune_l1_phi40_early_n3: ["model=finetune", "data=friction", "material=40", "ablation.layers=1", "window=early", "data.n_per_material=3", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      film: ["model=film", "data=friction", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      film_early: ["model=film", "data=friction", "window=early", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      baseline: ["model=baseline", "data=friction"]
