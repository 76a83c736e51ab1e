# No layer ablation: nothing to restrict. `model=finetune` with this option needs ablation.layers or ablation.blocks.
# Layer-restricted fine-tuning trains the first `layers` blocks, or exactly `blocks` (0-based ids), plus the encoder /
# decoder if asked; only model=finetune reads these keys (any other method refuses them).
layers: null
blocks: null
encoder: false
decoder: false
