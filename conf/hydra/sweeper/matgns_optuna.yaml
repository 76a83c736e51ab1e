# Optuna sweeper of our own (src/hydra_plugins/matgns_sweeper, logic in matgns.workflows.sweeps): ask-and-tell on current
# Optuna, sqlite storage so an interrupted study resumes. Search space in Hydra's grammar:
# choice(a, b) | range(a, b) | interval(a, b) | tag(log, interval(a, b)).
_target_: hydra_plugins.matgns_sweeper.OptunaSweeper
study_name: ${task_name}
storage: sqlite:///${paths.log_dir}/optuna/${hydra.sweeper.study_name}.db
direction: minimize
n_trials: 10
n_jobs: 1              # jobs per launch (parallel with a parallel launcher)
sampler:
  name: tpe            # tpe | random | grid | gp
  seed: ${seed}
params: {}
# A heterogeneous grid as named points, each a list of overrides (experiment=paper_friction / paper_cohesion);
# they become one categorical parameter `study_point`.
points: {}
