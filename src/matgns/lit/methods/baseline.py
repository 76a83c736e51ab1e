"""``model=baseline``: the paper's multi-task baseline, the material appended to every node's input, trained from
scratch in two stages (``workflows``' ``train_baseline``: the pretraining material, then all source materials)."""

from matgns.lit.module import GNSModule


class BaselineModule(GNSModule):
    method = "baseline"
    order = 3
    title = "the multi-task GNS (the material in every node's input)"
    sees_material = True
    material_input = True
    stages = 2

    @classmethod
    def run_summary(cls, model, ablation):
        return f"stage 1 on data={model['stage1']['data']['name']}, then stage 2 on this data"
