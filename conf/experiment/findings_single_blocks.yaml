# @package _global_
# Finding C1, second grid (README "The paper's findings at cpu scale"): fine-tune the fifth or the last block alone
# of the pretrained GNS (the shipped one) on the unseen angles of experiment=findings_layers (20, 35, 40 deg), 6
# points. Its own Optuna grid study, so each grid runs (and resumes) on its own, but the same folder:
# outputs/studies/findings_layers_<scale>/<point>, where `python analyze.py analysis=findings_layers` finds both.
defaults:
  - override /hydra/sweeper: matgns_optuna

optimized_metric: val/checkpoint_score
# A point whose final check rollout leaves the box is a result, not a failed trial: the study's analysis rolls every
# model out on the test columns; the check is recorded in its train_summary.json (final_rollout) and warned.
final_check_required: false

hydra:
  sweep:
    dir: ${paths.log_dir}/studies/findings_layers_${scale.name}
    subdir: ${study_point}
  sweeper:
    study_name: findings_single_blocks_${scale.name}
    n_trials: 1000          # the grid ends the study
    sampler:
      name: grid
    points:
      finetune_b{ablation.blocks}_phi{material}_s{seed}:
        overrides: ["model=finetune", "data=friction", "model.pretrained=shipped"]
        product: {material: [20, 35, 40], ablation.blocks: [[4], [9]], seed: [42, 43, 44]}
