# Local parallel multiruns (hydra-joblib-launcher): `python train.py -m hydra/launcher=parallel seed=1,2,3,4`.
# `hydra/launcher=joblib` (the plugin's own) starts one job per CPU core (n_jobs: -1); this preset starts 2 at once,
# the right number for a 2-core laptop. joblib limits each job's BLAS / OpenMP threads to cores // n_jobs.
# With our Optuna sweeper set hydra.sweeper.n_jobs to the same number: it launches its trials in batches of n_jobs.
defaults:
  - joblib

n_jobs: 2
