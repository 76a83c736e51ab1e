"""Command-line overrides that imply a config group choice (read before Hydra composes, so no heavy imports)."""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path

import yaml

ABLATION_OPTION = "ablation=layers"
_ABLATION_VALUE = re.compile(r"^ablation\.\w+=")
_CHOOSES_METHOD = re.compile(r"^(model|ablation)=")
_CHOOSES_DATA = re.compile(r"^data=(\w+)$")
_CHOOSES_MATERIAL = re.compile(r"^\+?material=")
ABLATION_DATA = "friction"  # the layer ablation's data preset (conf/ablation/layers.yaml)
CONF = Path(__file__).resolve().parents[3] / "conf"


def ablation_materials(args: Sequence[str], conf_dir: Path = CONF) -> list[str]:
    """The source materials of the data preset the layer ablation will use (``data=`` on the command line, else
    ``ABLATION_DATA``), as Hydra values; [] if the preset has no source list."""
    data = next((m.group(1) for a in args if (m := _CHOOSES_DATA.match(a))), ABLATION_DATA)
    path = Path(conf_dir) / "data" / f"{data}.yaml"
    if not path.is_file():
        return []
    source = (yaml.safe_load(path.read_text()) or {}).get("source") or []
    return [str(v).replace(" ", "") for v in source]


def implied_overrides(args: Sequence[str], conf_dir: Path = CONF) -> list[str]:
    """``args`` of ``python train.py ...`` with the config group choices they imply.

    An ``ablation.*`` value (``ablation.layers=1,2,10``) given without ``model=`` or ``ablation=`` is the paper's
    layer ablation: ``ablation=layers`` (fine-tuning of the pretrained model on a new material, ``data=friction``)
    is inserted before it, so ``python train.py -m ablation.layers=1,2,10`` fine-tunes instead of pretraining with
    the setting ignored, per material (``per_material``). The run's first log line says so, and
    ``.hydra/overrides.yaml`` records the choice. With ``model=`` given, nothing is added (any method but
    ``finetune`` refuses ``ablation.*``)."""
    out = list(args)
    if any(_CHOOSES_METHOD.match(a) for a in out):
        return out
    for i, arg in enumerate(out):
        if _ABLATION_VALUE.match(arg):
            return out[:i] + [ABLATION_OPTION] + out[i:] + per_material(out, conf_dir)
    return out


def per_material(args: Sequence[str], conf_dir: Path = CONF) -> list[str]:
    """The paper fine-tunes each material on its own: a layer ablation without ``material=`` sweeps the preset's
    source materials in a multirun (``material=20.0,25.0,35.0,40.0``) and takes the first one in a single run;
    the run's first log line names it."""
    if any(_CHOOSES_MATERIAL.match(a) for a in args):
        return []
    values = ablation_materials(args, conf_dir)
    if not values:
        return []
    multirun = any(a in ("-m", "--multirun") for a in args)
    return [f"material={','.join(values) if multirun else values[0]}"]
