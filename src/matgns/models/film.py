"""FiLM conditioning of a pretrained GNS on a material parameter kappa (the paper's mechanism).

For each conditioned block, Linear layers 2 and 3 of both the edge and the node MLP become
``h = relu(gamma * (W h_prev + b) + beta)`` (no ReLU after layer 3, as in the backbone) with
``z = MLP_cond(kappa) * h_prev`` and ``(gamma, beta) = MLP_FiLM(z)``. One conditioner (MLP_cond and MLP_FiLM) is
shared by all conditioned layers. Its last layer starts at zero with gamma = 1 + delta, so an untrained FiLM model
reproduces the pretrained model exactly. kappa is per graph and reaches every node and edge of that graph, so one
batch can mix materials.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

import torch
from torch import nn

from matgns.models.gns import GNS, GNSConfig
from matgns.models.mlp import MLP
from matgns.validation import check_ranges

FILM_LAYERS = (1, 2)  # Linear layers 2 and 3 of each MLP (0-based)


@dataclass(frozen=True)
class FiLMConfig:
    """Which blocks are conditioned (the first ``blocks``), kappa's size, and the conditioner's widths."""

    blocks: int = 1
    kappa_dim: int = 1
    cond_hidden: int = 64
    film_hidden: int = 64

    def validate(self, num_blocks: int) -> None:
        check_ranges("film", self, (
            ("blocks", 1 <= self.blocks <= num_blocks, f"1..{num_blocks} (the model's message-passing blocks)"),
            ("kappa_dim", self.kappa_dim >= 1, ">= 1"),
            ("cond_hidden", self.cond_hidden >= 1, ">= 1"),
            ("film_hidden", self.film_hidden >= 1, ">= 1"),
        ))  # fmt: skip


class FiLMConditioner(nn.Module):
    """MLP_cond: kappa -> a width-``width`` gate; MLP_FiLM: gated layer input -> (gamma, beta)."""

    def __init__(self, width: int, config: FiLMConfig):
        super().__init__()
        self.cond_mlp = MLP(config.kappa_dim, config.cond_hidden, width, num_hidden=1, layer_norm=False)
        self.film_mlp = MLP(width, config.film_hidden, 2 * width, num_hidden=1, layer_norm=False)
        last = self.film_mlp.linears[-1]
        nn.init.zeros_(last.weight)
        nn.init.zeros_(last.bias)
        self.block = 0  # set by FiLMGNS.process before each conditioned block (names what ``recorder`` gets)
        self.recorder: list[dict] | None = None  # when a list: every (gamma, beta) computed is appended

    def gates(self, kappa: torch.Tensor) -> torch.Tensor:
        """[B, kappa_dim] -> [B, width]."""
        return self.cond_mlp(kappa)

    def modulator(self, cond_rows: torch.Tensor, kind: str = ""):
        """The ``modulate`` hook of MLP.forward for rows (``kind``: nodes or edges) conditioned by ``cond_rows``."""

        def modulate(layer: int, pre_activation: torch.Tensor, layer_input: torch.Tensor) -> torch.Tensor:
            if layer not in FILM_LAYERS:
                return pre_activation
            delta_gamma, beta = self.film_mlp(cond_rows * layer_input).chunk(2, dim=-1)
            if self.recorder is not None:
                self.recorder.append({"block": self.block, "kind": kind, "layer": layer + 1,
                                      "gamma": (1.0 + delta_gamma).detach(), "beta": beta.detach()})  # fmt: skip
            return (1.0 + delta_gamma) * pre_activation + beta

        return modulate


class FiLMGNS(GNS):
    """A GNS whose first ``film.blocks`` blocks are FiLM-conditioned on per-graph ``material`` (kappa)."""

    def __init__(self, config: GNSConfig, metadata: Mapping[str, Any], film: FiLMConfig):
        if config.material_dim:
            raise ValueError("model.material_dim must be 0 for FiLM: kappa conditions the blocks, not the inputs")
        if config.hidden_dim != config.latent_dim:
            raise ValueError(f"FiLM needs hidden_dim == latent_dim (layers 2 and 3 share one conditioner); got "
                             f"{config.hidden_dim} and {config.latent_dim}")  # fmt: skip
        super().__init__(config, metadata)
        film.validate(config.num_message_passing)
        self.film_config = film
        self.film = FiLMConditioner(config.latent_dim, film)

    def node_features(self, position_seq, particle_type, batch, material=None):
        return super().node_features(position_seq, particle_type, batch, None)

    def process(self, x, edge_index, e, batch, material):
        if material is None or material.shape[-1] != self.film_config.kappa_dim:
            got = None if material is None else tuple(material.shape)
            raise ValueError(f"FiLM expects kappa [graphs, {self.film_config.kappa_dim}]; got {got}")
        cond = self.film.gates(material)[batch]
        for k, block in enumerate(self.processor):
            if k < self.film_config.blocks:
                self.film.block = k
                x, e = block(x, edge_index, e, film=self.film, cond=cond)
            else:
                x, e = block(x, edge_index, e)
        return x

    @contextmanager
    def recording(self) -> Iterator[list[dict]]:
        """Collect every (gamma, beta) the forward passes inside the block compute: dicts with ``block``,
        ``kind`` (edge / node), ``layer`` (2 or 3), ``gamma`` and ``beta`` [rows, width] (the FiLM PCA)."""
        records: list[dict] = []
        self.film.recorder = records
        try:
            yield records
        finally:
            self.film.recorder = None

    def freeze_backbone(self) -> None:
        """Only the conditioner trains (the paper's setting)."""
        for name, p in self.named_parameters():
            p.requires_grad = name.startswith("film.")
