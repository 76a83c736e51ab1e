"""The one MLP shape the GNS uses everywhere: Linear layers with ReLU between them, optional LayerNorm after."""

from __future__ import annotations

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
        last = len(self.linears) - 1
        for k, linear in enumerate(self.linears):
            h = linear(x)
            if modulate is not None:
                h = modulate(k, h, x)
            x = torch.relu(h) if k < last else h
        return self.norm(x)
