"""matgns: material-conditioned graph network simulators for granular flow.

Layers, top to bottom, each importing only the ones below it (tests/test_layers.py checks it):

- ``tasks``: what each entry script runs (one module per ``generate`` / ``train`` / ``evaluate`` / ``analyze`` /
  ``invert``), the start-up checks of its config (``config_checks``, ``preflight``), and ``builders`` (data
  modules, modules, trainers built from it): the only layer that reads a Hydra config;
- ``workflows``: training stages, dataset generation, evaluation, analyses, inversion, sweeps, given objects and
  plain values;
- ``lit``: one LightningModule per method over the shared backbone module, and ``checkpoints``;
- ``models`` (GNS, FiLM), ``data`` (trajectories, HDF5 store, the reference ``.npz`` format), ``mpm`` (the
  ground-truth Material Point Method), ``graph`` (radius graphs), ``viz`` (animations, snapshot figures), and
  ``rollout``, ``metrics``, ``physics``, ``objectives``, ``stats`` (bootstrap intervals, paired comparisons);
- small utilities: ``atomic`` (whole-or-nothing writes), ``diskcheck``, ``runtime`` (the allocator setting),
  ``validation``.
"""

__version__ = "0.1.0"
