# SLURM jobs with one GPU per task (hydra-submitit-launcher), one job (or Optuna trial) per array task:
#   python train.py -m hydra/launcher=slurm_gpu hydra.launcher.partition=<gpu partition> seed=1,2,3
# Every key of `hydra/launcher=submitit_slurm` can be overridden (qos, account, constraint, setup, ...).
# Submitit's logs, pickles and sbatch scripts go to hydra.launcher.submitit_folder (<sweep dir>/.submitit/%j).
defaults:
  - submitit_slurm

partition: null        # your cluster's GPU partition (see `sinfo -s`); null: the cluster's default partition
timeout_min: 240       # sbatch --time
# A job that reaches its time limit (or is preempted) is requeued up to this many times by submitit; the requeued
# job runs in the same job folder, so train.py resumes from its last.ckpt (auto_resume).
max_num_timeout: 3
nodes: 1
tasks_per_node: 1      # one process per GPU; DDP on one node: tasks_per_node=N trainer=ddp trainer.devices=N
gpus_per_node: ${.tasks_per_node}  # one GPU per task, all visible to the node's tasks (as Lightning's DDP expects)
cpus_per_task: 8       # data loading and, when the dataset is missing, its MPM generation workers
mem_gb: 32             # per node
array_parallelism: 16  # jobs of one multirun running at once
