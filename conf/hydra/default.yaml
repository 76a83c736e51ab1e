# Run folders under outputs/ (lightning-hydra-template convention).
run:
  dir: ${paths.log_dir}/${task_name}/runs/${now:%Y-%m-%d}_${now:%H-%M-%S}
sweep:
  dir: ${paths.log_dir}/${task_name}/multiruns/${now:%Y-%m-%d}_${now:%H-%M-%S}
  subdir: ${hydra.job.num}
job:
  chdir: false
# Probe the run / sweep folder before Hydra writes its config there: a full or read-only disk fails naming the
# folder instead of an OSError from inside Hydra (src/hydra_plugins/matgns_sweeper/run_folder.py).
callbacks:
  run_folder:
    _target_: hydra_plugins.matgns_sweeper.run_folder.RunFolderCheck
