"""The interaction block written literally as the paper's equations, with the concatenations.

``InteractionBlock`` computes the same function factorised (less work on the edges). This literal form is kept as
its specification: the tests check the fast block against it (forward and gradients), and
``benchmarks/gns_speed.py`` times it as the "before" row. It is never used to train or roll out.
"""

from __future__ import annotations

import torch

from matgns.models.gns import InteractionBlock


def concatenated_block_forward(
    block: InteractionBlock, x: torch.Tensor, edge_index: torch.Tensor, e: torch.Tensor, film=None,
    cond: torch.Tensor | None = None,
) -> tuple[torch.Tensor, torch.Tensor]:  # fmt: skip
    """e' = e + f([x_i, x_j, e_ij]);  x' = x + g([x_i, sum_j e'_ij])  (x_i receiver, x_j sender)."""
    senders, receivers = edge_index
    edge_cond = None if film is None else cond[receivers]
    edge_in = torch.cat([x[receivers], x[senders], e], dim=-1)
    e_new = block.edge_mlp(edge_in, modulate=None if film is None else film.modulator(edge_cond, "edge"))
    summed = e_new.new_zeros((x.shape[0], e_new.shape[-1])).index_add_(0, receivers, e_new)
    node_in = torch.cat([x, summed.to(x.dtype)], dim=-1)
    x_new = block.node_mlp(node_in, modulate=None if film is None else film.modulator(cond, "node"))
    return x + x_new, e + e_new
