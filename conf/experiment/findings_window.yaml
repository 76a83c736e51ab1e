# @package _global_
# Finding C3 at cpu scale (README "The paper's findings at cpu scale"): fine-tune the first block of the pretrained
# GNS (the shipped one) at 40 deg on the early window t / tau_c <= 1 only, 3 seeds, at two budgets against the full
# window (experiment=findings_layers, points finetune_l1_phi40_s{seed}: 1,500 steps of 2 = 2.63 passes over its
# 1,140 samples):
#   - early_s{seed}: equal gradient steps (1,500 steps of 2 = 21 passes over the 141 early-window samples; the
#     paper's 25 epochs of the early window would be 1,763 steps, about the same);
#   - early_epochs_s{seed}: equal epochs, 2.63 passes over the early window as the full window gets (186 steps).
# Issue 25: the first round matched steps only, so its early window over-fitted 21 passes of a tenth of the data.
# `python train.py -m experiment=findings_window` (rerun after an interruption: only unfinished points run), the
# full window's points by `python benchmarks/findings_gate.py --point 'findings_layers:finetune_l1_phi40_s{seed}'`,
# then `python analyze.py analysis=findings_window data=friction material=40`.
defaults:
  - override /hydra/sweeper: matgns_optuna

optimized_metric: val/checkpoint_score
# A point whose final check rollout leaves the box is a result, not a failed trial: the study's analysis rolls every
# model out on the test columns; the check is recorded in its train_summary.json (final_rollout) and warned.
final_check_required: false

hydra:
  sweep:
    dir: ${paths.log_dir}/studies/findings_window_${scale.name}
    subdir: ${study_point}
  sweeper:
    study_name: findings_window_${scale.name}
    n_trials: 1000          # the grid ends the study
    sampler:
      name: grid
    points:
      early_s{seed}:
        overrides: ["model=finetune", "data=friction", "material=40", "ablation.layers=1", "model.pretrained=shipped", "window=early"]
        product: {seed: [42, 43, 44]}
      # 2.6316 = 1,500 steps x 2 graphs / 1,140 full-window samples at 40 deg (the cpu friction preset)
      early_epochs_s{seed}:
        overrides: ["model=finetune", "data=friction", "material=40", "ablation.layers=1", "model.pretrained=shipped", "window=early", "model.epochs=2.6316"]
        product: {seed: [42, 43, 44]}
