# @package _global_
# The paper's cohesion study (phi = 0, c 0.5-1.25 kPa sources): per-value fine-tuning of the first 1, 5 and 10 blocks,
# everything at 1 kPa (sensitivity), FiLM on the first 5 blocks (full and early window), and the baseline.
# Points are override lists, or products of choices under a name template (matgns.workflows.sweeps.expand_points).
# `python train.py -m experiment=paper_cohesion` runs every point below once (an Optuna study with the grid sampler,
# sqlite storage: rerun the same command after an interruption and only unfinished points run), each in
# outputs/studies/paper_cohesion_<scale>/<point>; `python analyze.py analysis=collect sweep_dir=outputs/studies/paper_cohesion_cpu`
# tabulates them. Fine-tuning and FiLM start from the study's own pretraining point (it runs first).
defaults:
  - override /hydra/sweeper: matgns_optuna

optimized_metric: val/checkpoint_score
# A point whose final check rollout leaves the box is a result, not a failed trial: the study's analysis rolls every
# model out on the test columns; the check is recorded in its train_summary.json (final_rollout) and warned.
final_check_required: false

hydra:
  sweep:
    dir: ${paths.log_dir}/studies/paper_cohesion_${scale.name}
    subdir: ${study_point}
  sweeper:
    study_name: paper_cohesion_${scale.name}
    n_trials: 1000          # the grid ends the study
    sampler:
      name: grid
    points:
      pretrain: ["model=gns", "data=pretrain"]
      # per-value fine-tuning of the first blocks: one point per (material, depth), material slowest
      finetune_l{ablation.layers}_c{material}:
        overrides: ["model=finetune", "data=cohesion", "model.pretrained=${hydra.sweep.dir}/pretrain"]
        product: {material: [500, 750, 1000, 1250], ablation.layers: [1, 5, 10]}
      finetune_all_c1000: ["model=finetune", "data=cohesion", "material=1000", "ablation.layers=10", "ablation.encoder=true", "ablation.decoder=true", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      finetune_l5_c1000_early_n3: ["model=finetune", "data=cohesion", "material=1000", "ablation.layers=5", "window=early", "data.n_per_material=3", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      film: ["model=film", "data=cohesion", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      film_early: ["model=film", "data=cohesion", "window=early", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      baseline: ["model=baseline", "data=cohesion"]
