# @package _global_
# Finding C8, the compute-time table (the paper's Table "Computational time comparison": pretraining 192.96 h / 780
# epochs, fine-tuning 10 min / 25 epochs, FiLM 2.65 h / 25 epochs, one A100). Its three stages: the pretraining
# recipe (model=gns on data=pretrain), fine-tuning the first block at 40 deg and FiLM on the friction sources, each
# adaptation at the paper's 25 epochs (model.epochs) from the shipped model.
# At cpu scale the whole stages take hours (FiLM's 25 epochs: 57,000 steps), so the finding's table times each
# stage by its rate: `python benchmarks/findings_compute.py` trains these points' overrides for a short and a long
# number of steps and multiplies the cost of a step and of a validation out to the whole stage (the pretraining as
# shipped, 27,500 steps), then `python benchmarks/findings.py collect C8 --from outputs/compute`.
# Whole stages (a GPU, or time to spare): `python train.py -m experiment=findings_compute`, then
# `python analyze.py analysis=timing data=friction analysis.study_dir=outputs/studies/findings_compute_cpu`. A
# resumed point is timed over all its fits (every checkpoint carries the training time up to it:
# train_summary.json training_time_s), on one machine (a resume on other numerics is refused); one resumed from a
# checkpoint older than that covers only its last fit (analysis=timing warns).
defaults:
  - override /hydra/sweeper: matgns_optuna

optimized_metric: val/checkpoint_score
# A point whose final check rollout leaves the box is a result, not a failed trial: the study's analysis rolls every
# model out on the test columns; the check is recorded in its train_summary.json (final_rollout) and warned.
final_check_required: false

hydra:
  sweep:
    dir: ${paths.log_dir}/studies/findings_compute_${scale.name}
    subdir: ${study_point}
  sweeper:
    study_name: findings_compute_${scale.name}
    n_trials: 1000          # the grid ends the study
    sampler:
      name: grid
    points:
      pretrain: ["model=gns", "data=pretrain"]
      finetune_l1_phi40_e25: ["model=finetune", "data=friction", "material=40", "ablation.layers=1", "model.pretrained=shipped", "model.epochs=25"]
      film_e25: ["model=film", "data=friction", "model.pretrained=shipped", "model.epochs=25"]
