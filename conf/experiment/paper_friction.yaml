# @package _global_
# The paper's friction study (phi 20-40 deg sources, c = 0.1 kPa): per-angle fine-tuning of the first 1, 2 and 10 blocks,
# the fifth / last block alone and everything (sensitivity) at 40 deg, FiLM on block 1 (full and early window), baseline.
# `python train.py -m experiment=paper_friction` runs every point below once (an Optuna study with the grid sampler,
# sqlite storage: rerun the same command after an interruption and only unfinished points run), each in
# outputs/studies/paper_friction_<scale>/<point>; `python analyze.py analysis=collect sweep_dir=outputs/studies/paper_friction_cpu`
# tabulates them. Fine-tuning and FiLM start from the study's own pretraining point (it runs first).
defaults:
  - override /hydra/sweeper: matgns_optuna

optimized_metric: val/rollout_mse

hydra:
  sweep:
    dir: ${paths.log_dir}/studies/paper_friction_${scale.name}
    subdir: ${study_point}
  sweeper:
    study_name: paper_friction_${scale.name}
    n_trials: 1000          # the grid ends the study
    sampler:
      name: grid
    points:
      pretrain: ["model=gns", "data=pretrain"]
      finetune_l1_phi20: ["model=finetune", "data=friction", "material=20", "ablation.layers=1", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      finetune_l2_phi20: ["model=finetune", "data=friction", "material=20", "ablation.layers=2", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      finetune_l10_phi20: ["model=finetune", "data=friction", "material=20", "ablation.layers=10", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      finetune_l1_phi25: ["model=finetune", "data=friction", "material=25", "ablation.layers=1", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      finetune_l2_phi25: ["model=finetune", "data=friction", "material=25", "ablation.layers=2", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      finetune_l10_phi25: ["model=finetune", "data=friction", "material=25", "ablation.layers=10", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      finetune_l1_phi35: ["model=finetune", "data=friction", "material=35", "ablation.layers=1", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      finetune_l2_phi35: ["model=finetune", "data=friction", "material=35", "ablation.layers=2", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      finetune_l10_phi35: ["model=finetune", "data=friction", "material=35", "ablation.layers=10", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      finetune_l1_phi40: ["model=finetune", "data=friction", "material=40", "ablation.layers=1", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      finetune_l2_phi40: ["model=finetune", "data=friction", "material=40", "ablation.layers=2", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      finetune_l10_phi40: ["model=finetune", "data=friction", "material=40", "ablation.layers=10", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      finetune_b4_phi40: ["model=finetune", "data=friction", "material=40", "ablation.blocks=[4]", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      finetune_b9_phi40: ["model=finetune", "data=friction", "material=40", "ablation.blocks=[9]", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      finetune_all_phi40: ["model=finetune", "data=friction", "material=40", "ablation.layers=10", "ablation.encoder=true", "ablation.decoder=true", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      finetune_l1_phi40_early_n3: ["model=finetune", "data=friction", "material=40", "ablation.layers=1", "window=early", "data.n_per_material=3", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      film: ["model=film", "data=friction", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      film_early: ["model=film", "data=friction", "window=early", "model.pretrained=${hydra.sweep.dir}/pretrain"]
      baseline: ["model=baseline", "data=friction"]
