"""``model=film``: FiLM conditioning of a frozen pretrained GNS on kappa (the data preset's material_keys)."""

from matgns.lit.module import GNSModule
from matgns.models.film import FiLMConfig, FiLMGNS


class FiLMModule(GNSModule):
    """Only the conditioner trains; its last layer starts at zero, so the untrained model is the pretrained one."""

    method = "film"
    order = 2
    sees_material = True
    from_pretrained = True

    @classmethod
    def build_net(cls, config, metadata, adaptation):
        net = FiLMGNS(config, metadata, FiLMConfig(**dict(adaptation.get("film") or {})))
        net.freeze_backbone()
        return net

    @classmethod
    def adaptation_hparams(cls, ablation, model, material_keys):
        film = {str(k): v for k, v in dict(model["film"]).items()}  # plain values (a config's are resolved here)
        return {"method": cls.method, "film": film | {"kappa_dim": len(material_keys)}}
