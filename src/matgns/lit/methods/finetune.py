"""``model=finetune``: layer-restricted fine-tuning of a pretrained GNS (only the blocks ``ablation`` chooses)."""

from matgns.lit.module import GNSModule
from matgns.models.adaptation import restrict_training, trainable_block_ids
from matgns.models.gns import GNS


class FinetuneModule(GNSModule):
    """Trains the first ``ablation.layers`` blocks, or exactly ``ablation.blocks`` (0-based), and the encoder /
    decoder if asked; everything else stays frozen."""

    method = "finetune"
    order = 1
    from_pretrained = True

    @classmethod
    def build_net(cls, config, metadata, adaptation):
        net = GNS(config, metadata)
        ablation = dict(adaptation.get("ablation") or {})
        ids = trainable_block_ids(config.num_message_passing, ablation.get("layers"), ablation.get("blocks"))
        restrict_training(net, ids, bool(ablation.get("encoder", False)), bool(ablation.get("decoder", False)))
        return net

    @classmethod
    def adaptation_hparams(cls, ablation, model, material_keys):
        return {"method": cls.method, "ablation": dict(ablation)}
