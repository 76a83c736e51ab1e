"""``model=baseline``: the paper's multi-task baseline, the material appended to every node's input, trained from
scratch in two stages (``workflows``' ``train_baseline``: the pretraining material, then all source materials)."""

from matgns.lit.module import GNSModule


class BaselineModule(GNSModule):
    method = "baseline"
    order = 3
    sees_material = True
    material_input = True
    stages = 2
