"""Which parameters an adaptation method trains: layer-restricted fine-tuning and parameter counting."""

from __future__ import annotations

from collections.abc import Sequence

from torch import nn


def trainable_block_ids(num_blocks: int, layers: int | None = None, blocks: Sequence[int] | None = None) -> list[int]:
    """``layers=N``: the first N message-passing blocks; ``blocks=[k, ...]``: exactly those (0-based)."""
    if (layers is None) == (blocks is None):
        raise ValueError("give exactly one of ablation.layers (first N blocks) or ablation.blocks (a list)")
    if layers is not None:
        if not 1 <= int(layers) <= num_blocks:
            raise ValueError(f"ablation.layers={layers} is outside the allowed range 1..{num_blocks}")
        return list(range(int(layers)))
    ids = sorted({int(b) for b in blocks})
    bad = [b for b in ids if not 0 <= b < num_blocks]
    if bad or not ids:
        raise ValueError(f"ablation.blocks={list(blocks)} must name blocks in 0..{num_blocks - 1}")
    return ids


def restrict_training(model: nn.Module, block_ids: Sequence[int], encoder: bool = False,
                      decoder: bool = False) -> int:  # fmt: skip
    """Freeze everything but the chosen processor blocks (and optionally encoder / decoder); returns the
    number of trainable parameters."""
    wanted = tuple(f"processor.{k}." for k in block_ids)
    if encoder:
        wanted += ("node_encoder.", "edge_encoder.", "type_embedding.")
    if decoder:
        wanted += ("decoder.",)
    for name, p in model.named_parameters():
        p.requires_grad = name.startswith(wanted)
    return count_trainable(model)


def count_trainable(model: nn.Module) -> int:
    return sum(p.numel() for p in model.parameters() if p.requires_grad)
