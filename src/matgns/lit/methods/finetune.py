"""``model=finetune``: layer-restricted fine-tuning of a pretrained GNS (only the blocks ``ablation`` chooses)."""

from matgns.lit.module import GNSModule
from matgns.models.adaptation import restrict_training, trainable_block_ids
from matgns.models.gns import GNS


class FinetuneModule(GNSModule):
    """Trains the first ``ablation.layers`` blocks, or exactly ``ablation.blocks`` (0-based), and the encoder /
    decoder if asked; everything else stays frozen."""

    method = "finetune"
    order = 1
    title = "layer-restricted fine-tuning"
    from_pretrained = True
    reads_ablation = True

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

    @classmethod
    def trained_parts(cls, adaptation, num_blocks):
        ablation = dict(adaptation.get("ablation") or {})
        blocks = trainable_block_ids(num_blocks, ablation.get("layers"), ablation.get("blocks"))
        return {"method": cls.method, "blocks": blocks, "encoder": bool(ablation.get("encoder")),
                "decoder": bool(ablation.get("decoder"))}  # fmt: skip

    @classmethod
    def run_summary(cls, model, ablation):
        chosen = ", ".join(f"ablation.{k}={v}" for k, v in ablation.items() if v not in (None, False))
        return f"training {chosen}"
