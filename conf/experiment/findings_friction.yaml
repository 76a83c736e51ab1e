# @package _global_
# Finding C4 at cpu scale (README "The paper's findings at cpu scale"): one FiLM model (block 1, kappa = normalised
# tan phi) against the multi-task baseline on the friction sources 20, 25, 35, 40 deg, both from the shipped
# pretrained GNS; the first-block fine-tunings per angle come from experiment=findings_layers (20, 35, 40 deg) and
# this study's finetune_l1_phi25. The baseline's stage 1 is the shipped model (model.stage1.pretrained: the cpu
# budget; the paper trains it from scratch at 30 deg), its stage 2 1,000 steps of 8 graphs at lr 1e-4 (8,000
# samples, 2.7x FiLM's).
# `python train.py -m experiment=findings_friction` (rerun after an interruption: only unfinished points run), then
# `python analyze.py analysis=findings_friction`.
defaults:
  - override /hydra/sweeper: matgns_optuna

optimized_metric: val/checkpoint_score
# A point whose final check rollout leaves the box is a result, not a failed trial: the study's analysis rolls every
# model out on the test columns; the check is recorded in its train_summary.json (final_rollout) and warned.
final_check_required: false

hydra:
  sweep:
    dir: ${paths.log_dir}/studies/findings_friction_${scale.name}
    subdir: ${study_point}
  sweeper:
    study_name: findings_friction_${scale.name}
    n_trials: 1000          # the grid ends the study
    sampler:
      name: grid
    points:
      finetune_l1_phi25_s{seed}:
        overrides: ["model=finetune", "data=friction", "material=25", "ablation.layers=1", "model.pretrained=shipped"]
        product: {seed: [42, 43, 44]}
      film_s{seed}:
        overrides: ["model=film", "data=friction", "model.pretrained=shipped"]
        product: {seed: [42, 43, 44]}
      baseline_s{seed}:
        overrides: ["model=baseline", "data=friction", "model.stage1.pretrained=shipped", "model.max_steps=1000", "model.optimizer.lr=1.0e-4"]
        product: {seed: [42, 43, 44]}
      # the continued-training control (issue 25): the pretrained model trained as long again on its own data, all
      # of it trainable, so that a gain of FiLM over the pretrained model is not just more training
      continued_s{seed}:
        overrides: ["model=finetune", "data=pretrain", "ablation.layers=10", "ablation.encoder=true", "ablation.decoder=true", "model.pretrained=shipped"]
        product: {seed: [42, 43, 44]}
