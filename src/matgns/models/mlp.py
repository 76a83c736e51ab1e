"""The one MLP shape the GNS uses everywhere: Linear layers with ReLU between them, optional LayerNorm after."""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn


class MLP(nn.Module):
    """``in -> hidden x num_hidden -> out`` Linear layers, ReLU between (none after the last), then LayerNorm.

    The Linear layers are ``self.linears`` (index 0 = "layer 1") so adaptation methods can address "Linear
    layers 2 and 3" of a block's edge or node MLP, or modulate them (FiLM) through ``forward(..., modulate=)``.
    """

    def __init__(self, in_dim: int, hidden_dim: int, out_dim: int, num_hidden: int = 2, layer_norm: bool = True):
        super().__init__()
        if num_hidden < 1:
            raise ValueError(f"model.mlp_hidden_layers={num_hidden} must be >= 1")
        sizes = [in_dim] + [hidden_dim] * num_hidden + [out_dim]
        self.linears = nn.ModuleList(nn.Linear(a, b) for a, b in zip(sizes[:-1], sizes[1:]))
        self.norm = nn.LayerNorm(out_dim) if layer_norm else nn.Identity()

    def forward(self, x: torch.Tensor, modulate=None) -> torch.Tensor:
        """``modulate(layer_index, pre_activation, layer_input)`` may rescale a layer's output before its ReLU."""
        return self.from_first_layer(self.linears[0](x), x, modulate)

    def first_layer_blocks(self, sizes: Sequence[int]) -> list[torch.Tensor]:
        """Layer 1's weight split by input columns: for an input ``[a, b, ...]`` of those sizes,
        ``W [a, b] = W_a a + W_b b`` (views, so gradients reach the one stored weight)."""
        weight = self.linears[0].weight
        if sum(sizes) != weight.shape[1]:
            raise ValueError(f"input blocks {list(sizes)} do not add up to layer 1's {weight.shape[1]} inputs")
        return list(torch.split(weight, list(sizes), dim=1))

    def from_first_layer(self, pre_activation: torch.Tensor, layer_input: torch.Tensor | None = None,
                         modulate=None) -> torch.Tensor:  # fmt: skip
        """The rest of the MLP from layer 1's output ``W x + b`` (computed by the caller, e.g. factorised).

        ``layer_input`` is what ``modulate`` sees for layer 1; a factorised caller has no concatenated input, so
        it may pass None only when ``modulate`` leaves layer 1 alone (FiLM modulates layers 2 and 3).
        ReLUs run in place: a Linear's backward needs its input, never its output.
        """
        h, x = pre_activation, layer_input
        last = len(self.linears) - 1
        for k, linear in enumerate(self.linears):
            if k:
                h = linear(x)
            if modulate is not None:
                h = modulate(k, h, x)
            x = torch.relu_(h) if k < last else h
        return self.norm(x)
