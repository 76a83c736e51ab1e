# @package _global_
# Finding C1 at cpu scale (README "The paper's findings at cpu scale"): fine-tune the pretrained GNS (by default
# the shipped one) on friction angles it never saw, training the first 1, 2, 3, 5 or 10 blocks, 3 seeds each (45 points); the
# fifth or the last block alone are experiment=findings_single_blocks (6 points, same folder, its own study; block 1
# alone is the first point here). One Optuna grid study, sqlite storage: `python train.py -m
# experiment=findings_layers` runs every point once, and rerunning it after an interruption runs only the unfinished
# ones, each in outputs/studies/findings_layers_<scale>/<point>. Then `python analyze.py analysis=findings_layers`
# rolls every model of both grids found there out on the test trajectories of its material.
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
    study_name: findings_layers_${scale.name}
    n_trials: 1000          # the grid ends the study
    sampler:
      name: grid
    points:
      # 3 training seeds per configuration (issue 25: a verdict rests on differences larger than the seeds' spread)
      finetune_l{ablation.layers}_phi{material}_s{seed}:
        overrides: ["model=finetune", "data=friction", "model.pretrained=shipped"]
        product: {material: [20, 35, 40], ablation.layers: [1, 2, 3, 5, 10], seed: [42, 43, 44]}
