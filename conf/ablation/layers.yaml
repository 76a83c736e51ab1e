# @package _global_
# The paper's layer ablation: fine-tune the pretrained GNS (model=finetune, model.pretrained=best of the newest
# pretraining run) on a new material (data=friction: the source angles 20-40 deg) training only the first
# `ablation.layers` blocks, or exactly `ablation.blocks`. `python train.py -m ablation.layers=1,2,10` runs it:
# train.py chooses this option for an `ablation.*` override given without `model=` or `ablation=` (and says so).
# A `model=` / `data=` / `material=` on the command line still wins over the choices below. Without `material=`,
# train.py sweeps the preset's source materials in a multirun (per-material fine-tuning, as the paper) and takes the
# first in a single run (matgns.tasks.overrides.per_material).
defaults:
  - /ablation/none@ablation
  - override /model: finetune
  - override /data: friction
