"""The graph network simulator: MLP blocks, interaction blocks (PyG MessagePassing) and the GNS itself."""

from matgns.models.gns import GNS, GNSConfig
from matgns.models.mlp import MLP

__all__ = ["GNS", "GNSConfig", "MLP"]
