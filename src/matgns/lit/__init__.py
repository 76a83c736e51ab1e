"""The Lightning layer: the LightningModule of each method over one shared GNS backbone (``module``) and every
checkpoint operation (``checkpoints``). Imports only models / data / graph / metrics below it."""

from matgns.lit.checkpoints import (
    UnsafeCheckpointError,
    load_checkpoint,
    load_module,
    load_pretrained,
)
from matgns.lit.module import METHODS, GNSModule, build_network, exponential_decay

__all__ = ["METHODS", "GNSModule", "UnsafeCheckpointError", "build_network", "exponential_decay", "load_checkpoint",
           "load_module", "load_pretrained"]
