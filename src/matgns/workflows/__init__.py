"""Workflows: training stages, dataset generation, evaluation, analyses, inversion and sweeps. They import only
``matgns.lit`` and the layers below it (models, data, mpm, graph, viz, the small utilities), never ``tasks``."""
