# @package _global_
# Finding C5 at cpu scale (README "The paper's findings at cpu scale"): FiLM on the first 5 blocks (kappa =
# normalised cohesion, data=cohesion's film_blocks) against the multi-task baseline on the cohesion sources 0.5-1.25
# kPa, both from the shipped pretrained GNS (phi = 30 deg, c = 0.1 kPa). The baseline's stage 1 is the shipped model
# (model.stage1.pretrained: the cpu budget), its stage 2 1,000 steps of 8 graphs at lr 1e-4 (8,000 samples, 2.7x
# FiLM's). The FiLM model is also the surrogate of finding C6 (invert.py).
# `python train.py -m experiment=findings_cohesion` (rerun after an interruption: only unfinished points run), then
# `python analyze.py analysis=findings_cohesion data=cohesion`.
defaults:
  - override /hydra/sweeper: matgns_optuna

optimized_metric: val/checkpoint_score
# A point whose final check rollout leaves the box is a result, not a failed trial: the study's analysis rolls every
# model out on the test columns; the check is recorded in its train_summary.json (final_rollout) and warned.
final_check_required: false

hydra:
  sweep:
    dir: ${paths.log_dir}/studies/findings_cohesion_${scale.name}
    subdir: ${study_point}
  sweeper:
    study_name: findings_cohesion_${scale.name}
    n_trials: 1000          # the grid ends the study
    sampler:
      name: grid
    points:
      film_s{seed}:
        overrides: ["model=film", "data=cohesion", "model.pretrained=shipped"]
        product: {seed: [42, 43, 44]}
      baseline_s{seed}:
        overrides: ["model=baseline", "data=cohesion", "model.stage1.pretrained=shipped", "model.max_steps=1000", "model.optimizer.lr=1.0e-4"]
        product: {seed: [42, 43, 44]}
