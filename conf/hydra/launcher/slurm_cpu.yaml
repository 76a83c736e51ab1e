# SLURM jobs on CPU nodes (hydra-submitit-launcher): MPM dataset generation or CPU training, one job per task:
#   python generate.py -m hydra/launcher=slurm_cpu hydra.launcher.partition=<cpu partition> ...
defaults:
  - submitit_slurm

partition: null        # your cluster's CPU partition (see `sinfo -s`); null: the cluster's default partition
timeout_min: 240       # sbatch --time
nodes: 1
tasks_per_node: 1
gpus_per_node: null
cpus_per_task: 8       # the MPM runs one Warp CPU kernel per worker: set `workers` to this
mem_gb: 16
array_parallelism: 64
