"""The Lightning layer: one LightningModule per method (``methods``) over one shared backbone module (``module``)
and every checkpoint operation (``checkpoints``). Imports only models / data / graph and the small utilities."""

from matgns.lit import methods  # noqa: F401  (registers every method's class in METHODS)
from matgns.lit.checkpoints import (
    UnsafeCheckpointError,
    load_checkpoint,
    load_module,
    load_pretrained,
)
from matgns.lit.module import METHODS, GNSModule, build_network, exponential_decay, method_class

__all__ = ["METHODS", "GNSModule", "UnsafeCheckpointError", "build_network", "exponential_decay", "load_checkpoint",
           "load_module", "load_pretrained", "method_class"]
