# DDP on CPU processes (gloo): `trainer=ddp_cpu` runs 2 processes here (tests/test_ddp.py); Lightning gives each
# cpus // 2 torch threads (1 here) unless OMP_NUM_THREADS is set. Measured on this 2-core machine
# (benchmarks/ddp_speed.py, data=cohesion, global batch 8): 0.432 s per step against 0.491 s for one process,
# 1.14x (1.06-1.26x per round), plus ~6 s more start-up. Not the default: Lightning starts the second rank by
# rerunning the command, which a local multirun (-m) cannot do (refused at start-up).
defaults:
  - default
accelerator: cpu
devices: 2
strategy: ddp
