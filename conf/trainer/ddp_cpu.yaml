# DDP on CPU processes (gloo): `trainer=ddp_cpu` runs 2 processes here (tests/test_ddp.py). For trying DDP
# without GPUs; on this 2-core machine it is not faster than one process.
defaults:
  - default
accelerator: cpu
devices: 2
strategy: ddp
