# @package _global_
# Finding C7 at cpu scale, data efficiency (README "The paper's findings at cpu scale"): the paper trains FiLM on
# 12 trajectories per material, "a 3-fold data reduction compared to baseline multi-task learning" (36). At cpu
# scale the cohesion preset has 12 training columns per source cohesion, so the same 3-fold ratio is FiLM from 4
# columns per material against the baseline from all 12 (C5's baseline_s{seed}, not retrained here), with the
# baseline from 4 beside them (does the baseline lose more when its data is cut?). Every point keeps C5's budget of
# its method (FiLM: model.max_steps; baseline: stage 2 of 1,000 steps at lr 1e-4), so the data is the only change.
# `python train.py -m experiment=findings_cohesion` first (the 12-column models), then
# `python train.py -m experiment=findings_data` and `python analyze.py analysis=findings_data data=cohesion`.
defaults:
  - override /hydra/sweeper: matgns_optuna

optimized_metric: val/checkpoint_score
# A point whose final check rollout leaves the box is a result, not a failed trial: the study's analysis rolls every
# model out on the test columns; the check is recorded in its train_summary.json (final_rollout) and warned.
final_check_required: false

hydra:
  sweep:
    dir: ${paths.log_dir}/studies/findings_data_${scale.name}
    subdir: ${study_point}
  sweeper:
    study_name: findings_data_${scale.name}
    n_trials: 1000          # the grid ends the study
    sampler:
      name: grid
    points:
      film_n4_s{seed}:
        overrides: ["model=film", "data=cohesion", "model.pretrained=shipped", "data.n_per_material=4"]
        product: {seed: [42, 43, 44]}
      baseline_n4_s{seed}:
        overrides: ["model=baseline", "data=cohesion", "model.stage1.pretrained=shipped", "model.max_steps=1000", "model.optimizer.lr=1.0e-4", "data.n_per_material=4"]
        product: {seed: [42, 43, 44]}
