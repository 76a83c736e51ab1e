"""Command-line overrides that imply a config group choice (read before Hydra composes, so no heavy imports)."""

from __future__ import annotations

import re
from collections.abc import Sequence

ABLATION_OPTION = "ablation=layers"
_ABLATION_VALUE = re.compile(r"^ablation\.\w+=")
_CHOOSES_METHOD = re.compile(r"^(model|ablation)=")


def implied_overrides(args: Sequence[str]) -> list[str]:
    """``args`` of ``python train.py ...`` with the config group choices they imply.

    An ``ablation.*`` value (``ablation.layers=1,2,10``) given without ``model=`` or ``ablation=`` is the paper's
    layer ablation: ``ablation=layers`` (fine-tuning of the pretrained model on a new material, ``data=friction``)
    is inserted before it, so ``python train.py -m ablation.layers=1,2,10`` fine-tunes instead of pretraining with
    the setting ignored. The run's first log line says so, and ``.hydra/overrides.yaml`` records the choice. With
    ``model=`` given, nothing is added (any method but ``finetune`` refuses ``ablation.*``)."""
    out = list(args)
    if any(_CHOOSES_METHOD.match(a) for a in out):
        return out
    for i, arg in enumerate(out):
        if _ABLATION_VALUE.match(arg):
            return out[:i] + [ABLATION_OPTION] + out[i:]
    return out
