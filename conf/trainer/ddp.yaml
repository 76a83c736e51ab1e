# Lightning DDP on every GPU of this node (`trainer=ddp`; several nodes: `trainer.num_nodes=N`, under SLURM with
# hydra/launcher=slurm_gpu). Each process takes `loader.batch_size` samples per step, so the global batch is
# batch_size x devices x num_nodes; the loss is the mean over the global batch, so a run matches a single process
# with that batch size (tests/test_ddp.py). The learning rate is not rescaled: set model.optimizer.lr yourself.
defaults:
  - default
accelerator: gpu
devices: -1
strategy: ddp
precision: 32-true
