# @package _global_
# Equal budgets, step one (issue 25): each adaptation method at its own tuned learning rate, from the same small
# search. FiLM used 1e-3 and fine-tuning and the baseline 1e-4 because their configs said so; here every method
# gets the same grid (1e-4, 3e-4, 1e-3; 25 epochs, model.epochs) on the friction sources from the shipped model, and
# its tuned rate is the one with the lowest best validation rollout MSE (the leak-free validation columns). One
# Optuna grid study, resumable; then `python benchmarks/findings.py` reads the points' train_summary.json.
# `python train.py -m experiment=findings_lr`
# At cpu scale 25 epochs of FiLM are 57,000 steps (38x the findings' budget): the budget_* points run the same grid
# at the budgets the findings' models trained with (1,500 steps of 2; the baseline's points are at its budget
# already), so that the rate each finding used is tested against the others at its own budget:
# `python benchmarks/findings_gate.py --point 'findings_lr:budget_*' --point 'findings_lr:baseline_*'`
defaults:
  - override /hydra/sweeper: matgns_optuna

optimized_metric: val/checkpoint_score
# A point whose final check rollout leaves the box is a result, not a failed trial: the study's analysis rolls every
# model out on the test columns; the check is recorded in its train_summary.json (final_rollout) and warned.
final_check_required: false

hydra:
  sweep:
    dir: ${paths.log_dir}/studies/findings_lr_${scale.name}
    subdir: ${study_point}
  sweeper:
    study_name: findings_lr_${scale.name}
    n_trials: 1000          # the grid ends the study
    sampler:
      name: grid
    points:
      finetune_l1_phi40_lr{model.optimizer.lr}:
        overrides: ["model=finetune", "data=friction", "material=40", "ablation.layers=1", "model.pretrained=shipped", "model.epochs=25"]
        product: {model.optimizer.lr: [1.0e-4, 3.0e-4, 1.0e-3]}
      film_lr{model.optimizer.lr}:
        overrides: ["model=film", "data=friction", "model.pretrained=shipped", "model.epochs=25"]
        product: {model.optimizer.lr: [1.0e-4, 3.0e-4, 1.0e-3]}
      # the baseline's stage 2 (its budget in steps: a staged method takes no model.epochs)
      baseline_lr{model.optimizer.lr}:
        overrides: ["model=baseline", "data=friction", "model.stage1.pretrained=shipped", "model.max_steps=1000"]
        product: {model.optimizer.lr: [1.0e-4, 3.0e-4, 1.0e-3]}
      # the findings' budgets (1,500 steps of 2: scale.train.adapt_max_steps), the same grid
      budget_finetune_l1_phi40_lr{model.optimizer.lr}:
        overrides: ["model=finetune", "data=friction", "material=40", "ablation.layers=1", "model.pretrained=shipped"]
        product: {model.optimizer.lr: [1.0e-4, 3.0e-4, 1.0e-3]}
      budget_film_lr{model.optimizer.lr}:
        overrides: ["model=film", "data=friction", "model.pretrained=shipped"]
        product: {model.optimizer.lr: [1.0e-4, 3.0e-4, 1.0e-3]}
