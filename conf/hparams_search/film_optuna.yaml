# @package _global_
# `python train.py -m hparams_search=film_optuna`: Optuna (TPE) over FiLM's learning rate and conditioner widths,
# minimising the chosen checkpoint's val/checkpoint_score (rollouts leaving the box first, then rollout MSE);
# sqlite storage under outputs/optuna/, so rerunning resumes.
defaults:
  - override /hydra/sweeper: matgns_optuna
  - override /model: film

optimized_metric: val/checkpoint_score

hydra:
  sweeper:
    study_name: film_${data.name}_${scale.name}
    n_trials: 20
    sampler:
      name: tpe
    params:
      model.optimizer.lr: tag(log, interval(1e-4, 1e-2))
      model.film.cond_hidden: choice(32, 64, 128)
      model.film.film_hidden: choice(32, 64, 128)
