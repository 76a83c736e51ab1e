"""``model=film``: FiLM conditioning of a frozen pretrained GNS on kappa (the data preset's material_keys)."""

from dataclasses import asdict

from matgns.lit.module import GNSModule
from matgns.models.film import FiLMConfig, FiLMGNS


class FiLMModule(GNSModule):
    """Only the conditioner trains; its last layer starts at zero, so the untrained model is the pretrained one."""

    method = "film"
    order = 2
    title = "FiLM conditioning"
    sees_material = True
    from_pretrained = True
    adds_modules = True

    @classmethod
    def build_net(cls, config, metadata, adaptation):
        net = FiLMGNS(config, metadata, FiLMConfig(**dict(adaptation.get("film") or {})))
        net.freeze_backbone()
        return net

    @classmethod
    def adaptation_hparams(cls, ablation, model, material_keys):
        film = {str(k): v for k, v in dict(model["film"]).items()}  # plain values (a config's are resolved here)
        return {"method": cls.method, "film": film | {"kappa_dim": len(material_keys)}}

    @classmethod
    def trained_parts(cls, adaptation, num_blocks):
        try:
            config = FiLMConfig(**dict(adaptation.get("film") or {}))
        except TypeError as err:
            raise ValueError(f"film: {err}; allowed keys: blocks, cond_hidden, film_hidden") from err
        config.validate(num_blocks)
        return {"method": cls.method, **{f"film.{k}": v for k, v in asdict(config).items()}}

    @classmethod
    def run_summary(cls, model, ablation):
        return f"conditioning blocks 1..{model['film']['blocks']} on kappa"
