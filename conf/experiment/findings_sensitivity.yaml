# @package _global_
# Finding C2 at cpu scale (README "The paper's findings at cpu scale"): the shipped pretrained GNS fine-tuned at
# 40 deg with every weight trainable (encoder, the 10 blocks, decoder), 3 seeds, for the parameter-update
# sensitivity (analysis=sensitivity, one per seed). Its control is C4's continued training (findings_friction,
# points continued_s{seed}: the same, every weight trainable, on the pretrained model's own 30 deg data), so that
# a concentration of the update that is not about the new material shows. `python train.py -m
# experiment=findings_sensitivity` (or benchmarks/findings_gate.py --point 'findings_sensitivity:*_s{seed}'), then
# per seed `python analyze.py analysis=sensitivity analysis.pretrained=shipped analysis.finetuned=<point>` and the
# gate's `python analyze.py analysis=findings_sensitivity data=friction material=40`.
defaults:
  - override /hydra/sweeper: matgns_optuna

optimized_metric: val/checkpoint_score
# A point whose final check rollout leaves the box is a result, not a failed trial: the study's analysis rolls every
# model out on the test columns; the check is recorded in its train_summary.json (final_rollout) and warned.
final_check_required: false

hydra:
  sweep:
    dir: ${paths.log_dir}/studies/findings_sensitivity_${scale.name}
    subdir: ${study_point}
  sweeper:
    study_name: findings_sensitivity_${scale.name}
    n_trials: 1000          # the grid ends the study
    sampler:
      name: grid
    points:
      finetune_all_phi40_s{seed}:
        overrides: ["model=finetune", "data=friction", "material=40", "ablation.layers=10", "ablation.encoder=true", "ablation.decoder=true", "model.pretrained=shipped"]
        product: {seed: [42, 43, 44]}
