"""The graph network simulator (Sanchez-Gonzalez et al. 2020) with the reference GNS feature construction.

Inputs follow the reference implementations (DeepMind learning_to_simulate; geoelements gns after its
December 2024 edge-update fix) so their datasets, metadata and checkpoints make sense here:

* node features: the 5 most recent velocities (per-frame differences, dt = 1), normalised with the dataset's
  velocity statistics; the distances of the latest position to the lower and upper bound of each axis over
  the connectivity radius R (or ``boundary_range``), clipped to [-1, 1]; a learned particle-type embedding;
  optional material features (the multi-task baseline) -> 30 (+ M) in 2D;
* edge features: relative displacement (sender - receiver) / R and its norm -> 3 in 2D;
* encoder MLPs, ``num_message_passing`` unshared interaction blocks (edge MLP on [x_i, x_j, e_ij], sum
  aggregation, node MLP on [x_i, sum], LayerNorm, residuals on nodes and edges), a decoder MLP without
  LayerNorm -> normalised acceleration; x' = x + v + a in per-frame units.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields
from typing import Any

import torch
from torch import nn
from torch_geometric.nn import MessagePassing

from matgns.data.trajectory import KINEMATIC_TYPE
from matgns.graph import radius_graph
from matgns.models.mlp import MLP
from matgns.validation import check_ranges

INPUT_SEQUENCE_LENGTH = 6


@dataclass(frozen=True)
class GNSConfig:
    """Sizes of the network; defaults are the reference GNS (latent 128, 10 blocks, 2 hidden layers of 128)."""

    dim: int = 2
    latent_dim: int = 128
    hidden_dim: int = 128
    mlp_hidden_layers: int = 2
    num_message_passing: int = 10
    num_particle_types: int = 9
    type_embedding_dim: int = 16
    material_dim: int = 0
    connectivity_radius: float = 0.025
    # Distance over which the wall features vary (they are clipped at +-1 beyond it); None: R, the reference's.
    # The MPM's walls act about one grid cell early on arriving material, so with R below the cell size the
    # model would not see a wall until a particle is past where the MPM stops it (README "A usable cpu-scale GNS").
    boundary_range: float | None = None
    # Walls as nodes too (boundary nodes, as BGNN): every particle within R of a wall, or past it, gets a kinematic
    # node at rest at its closest wall point, so walls enter message passing with edge features, and a particle
    # that has crossed a wall still has a neighbour inside pulling it back. False: the reference's features only.
    wall_nodes: bool = False
    noise_std: float = 6.7e-4
    max_neighbors: int = 128
    input_sequence_length: int = INPUT_SEQUENCE_LENGTH

    def __post_init__(self) -> None:
        checks = (
            ("dim", self.dim in (2, 3), "2 or 3"),
            ("latent_dim", self.latent_dim >= 1, ">= 1"),
            ("hidden_dim", self.hidden_dim >= 1, ">= 1"),
            ("mlp_hidden_layers", self.mlp_hidden_layers >= 1, ">= 1"),
            ("num_message_passing", self.num_message_passing >= 1, ">= 1"),
            ("num_particle_types", self.num_particle_types >= 1, ">= 1"),
            ("type_embedding_dim", self.type_embedding_dim >= 0, ">= 0"),
            ("material_dim", self.material_dim >= 0, ">= 0"),
            ("connectivity_radius", self.connectivity_radius > 0, "> 0 m"),
            ("boundary_range", self.boundary_range is None or self.boundary_range > 0, "> 0 m, or null (R)"),
            ("noise_std", self.noise_std >= 0, ">= 0"),
            ("max_neighbors", self.max_neighbors >= 1, ">= 1"),
            ("input_sequence_length", self.input_sequence_length >= 2, ">= 2 frames"),
        )
        check_ranges("model", self, checks)

    @property
    def num_velocities(self) -> int:
        return self.input_sequence_length - 1

    @property
    def node_in_dim(self) -> int:
        return self.num_velocities * self.dim + 2 * self.dim + self.type_embedding_dim + self.material_dim

    @property
    def edge_in_dim(self) -> int:
        return self.dim + 1

    @classmethod
    def from_dict(cls, values: Mapping[str, Any]) -> GNSConfig:
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(values) - known)
        if unknown:
            raise ValueError(f"unknown model key(s) {unknown}; allowed: {sorted(known)}")
        return cls(**dict(values))


class InteractionBlock(MessagePassing):
    """One message-passing step: e' = e + f([x_i, x_j, e]), x' = x + g([x_i, sum_j e'_ij]) (PyG idiom).

    Layer 1 of each MLP is applied factorised, which is the same function with less work on the edges:
    ``W [x_i, x_j, e] + b = (W_i x)_i + (W_j x)_j + W_e e + b``, so the nodes are projected once (N rows) and
    the projections gathered, instead of concatenating and multiplying 3 x latent columns on every edge (E rows,
    E ~ 9-30 N); likewise ``W [x, s] = W_x x + W_s s`` for the node MLP. Parameters and checkpoints are those of
    the concatenated form (``edge_mlp.linears[0]`` keeps its 3 x latent inputs).
    """

    def __init__(self, latent_dim: int, hidden_dim: int, mlp_hidden_layers: int):
        super().__init__(aggr="add")
        self.latent_dim = latent_dim
        self.edge_mlp = MLP(3 * latent_dim, hidden_dim, latent_dim, mlp_hidden_layers)
        self.node_mlp = MLP(2 * latent_dim, hidden_dim, latent_dim, mlp_hidden_layers)

    def forward(
        self, x: torch.Tensor, edge_index: torch.Tensor, e: torch.Tensor, film=None, cond: torch.Tensor | None = None
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """``film`` (a FiLM conditioner) with ``cond`` [N, width] (per-node conditioning rows) modulates Linear
        layers 2 and 3 of both MLPs; edges take their receiver's row."""
        latent = self.latent_dim
        w_receiver, w_sender, w_edge = self.edge_mlp.first_layer_blocks((latent, latent, latent))
        # Two contiguous [N, hidden] for the gathers; layer 1's bias rides on the receiver part (N rows, not E).
        receiver_part = torch.addmm(self.edge_mlp.linears[0].bias, x, w_receiver.t())
        sender_part = x @ w_sender.t()
        edge_cond = None if film is None else cond[edge_index[1]]
        e_new = self.edge_updater(edge_index, receiver_part=receiver_part, sender_part=sender_part, e=e,
                                  w_edge=w_edge, film=film, edge_cond=edge_cond)  # fmt: skip
        # Summed in the node stream's dtype (float32 under bf16 autocast: each receiver adds ~9-30 edges).
        aggregated = self.propagate(edge_index, e=e_new.to(x.dtype), size=(x.shape[0], x.shape[0]))
        w_node, w_sum = self.node_mlp.first_layer_blocks((latent, latent))
        h = torch.addmm(self.node_mlp.linears[0].bias, x, w_node.t())
        h += aggregated @ w_sum.t()
        modulate = None if film is None else film.modulator(cond, "node")
        return x + self.node_mlp.from_first_layer(h, modulate=modulate), e + e_new

    def edge_update(
        self, receiver_part_i: torch.Tensor, sender_part_j: torch.Tensor, e: torch.Tensor, w_edge: torch.Tensor,
        film=None, edge_cond: torch.Tensor | None = None,
    ) -> torch.Tensor:  # fmt: skip
        """f([x_i, x_j, e_ij]) with layer 1 as ``(W_i x + b)_i + (W_j x)_j + W_e e_ij``."""
        h = e @ w_edge.t()
        h += receiver_part_i
        h += sender_part_j
        modulate = None if film is None else film.modulator(edge_cond, "edge")
        return self.edge_mlp.from_first_layer(h, modulate=modulate)

    def message(self, e: torch.Tensor) -> torch.Tensor:
        return e

    def aggregate(self, inputs: torch.Tensor, index: torch.Tensor, ptr=None, dim_size: int | None = None):
        """Sum of the incoming edges per receiver; ``index_add_`` (one index per row) rather than PyG's default
        ``scatter_add_`` over an index expanded to every element."""
        return inputs.new_zeros((dim_size, inputs.shape[-1])).index_add_(0, index, inputs)


class GNS(nn.Module):
    """Encoder-processor-decoder that maps the last positions of every particle to its next acceleration.

    Dataset statistics and bounds are buffers, so a checkpoint carries everything needed to run it.
    """

    def __init__(self, config: GNSConfig, metadata: Mapping[str, Any]):
        super().__init__()
        self.config = config
        c = config
        dim = int(metadata["dim"])
        if dim != c.dim:
            raise ValueError(f"dataset dim={dim} differs from model.dim={c.dim}")
        noise = c.noise_std
        keys = ("vel_mean", "vel_std", "acc_mean", "acc_std")
        stats = {k: torch.as_tensor(metadata[k], dtype=torch.float32) for k in keys}
        for key, value in stats.items():
            if value.shape != (dim,):
                raise ValueError(f"metadata.{key} has shape {tuple(value.shape)}; expected ({dim},)")
        self.register_buffer("vel_mean", stats["vel_mean"])
        self.register_buffer("vel_std", torch.sqrt(stats["vel_std"] ** 2 + noise**2))
        self.register_buffer("acc_mean", stats["acc_mean"])
        self.register_buffer("acc_std", torch.sqrt(stats["acc_std"] ** 2 + noise**2))
        bounds = torch.as_tensor(metadata["bounds"], dtype=torch.float32)
        if bounds.shape != (dim, 2):
            raise ValueError(f"metadata.bounds has shape {tuple(bounds.shape)}; expected ({dim}, 2)")
        self.register_buffer("bounds", bounds)

        self.type_embedding = nn.Embedding(c.num_particle_types, c.type_embedding_dim) if c.type_embedding_dim else None
        self.node_encoder = MLP(c.node_in_dim, c.hidden_dim, c.latent_dim, c.mlp_hidden_layers)
        self.edge_encoder = MLP(c.edge_in_dim, c.hidden_dim, c.latent_dim, c.mlp_hidden_layers)
        self.processor = nn.ModuleList(
            InteractionBlock(c.latent_dim, c.hidden_dim, c.mlp_hidden_layers) for _ in range(c.num_message_passing)
        )
        self.decoder = MLP(c.latent_dim, c.hidden_dim, c.dim, c.mlp_hidden_layers, layer_norm=False)

    # ------------------------------------------------------------------ features
    def build_graph(self, positions: torch.Tensor, batch: torch.Tensor) -> torch.Tensor:
        """Neighbours within R (self included) of the latest positions, per graph."""
        return radius_graph(positions, self.config.connectivity_radius, batch, loop=True,
                            max_num_neighbors=self.config.max_neighbors)  # fmt: skip

    def node_features(
        self, position_seq: torch.Tensor, particle_type: torch.Tensor, batch: torch.Tensor,
        material: torch.Tensor | None = None,
    ) -> torch.Tensor:  # fmt: skip
        """[N, 5 D + 2 D + embedding + M] from positions [N, 6, D] (see the module docstring)."""
        velocities = position_seq[:, 1:] - position_seq[:, :-1]
        parts = [((velocities - self.vel_mean) / self.vel_std).flatten(1)]
        last = position_seq[:, -1]
        reach = self.config.boundary_range or self.config.connectivity_radius
        lower = (last - self.bounds[:, 0]) / reach
        upper = (self.bounds[:, 1] - last) / reach
        parts.append(torch.clamp(torch.cat([lower, upper], dim=-1), -1.0, 1.0))
        if self.type_embedding is not None:
            parts.append(self.type_embedding(particle_type))
        if self.config.material_dim:
            if material is None or material.shape[-1] != self.config.material_dim:
                got = None if material is None else tuple(material.shape)
                raise ValueError(f"model expects material features of size {self.config.material_dim}; got {got}")
            parts.append(material[batch])
        return torch.cat(parts, dim=-1)

    def edge_features(self, positions: torch.Tensor, edge_index: torch.Tensor) -> torch.Tensor:
        senders, receivers = edge_index
        displacement = (positions[senders] - positions[receivers]) / self.config.connectivity_radius
        return torch.cat([displacement, displacement.norm(dim=-1, keepdim=True)], dim=-1)

    def with_wall_nodes(
        self, position_seq: torch.Tensor, particle_type: torch.Tensor, batch: torch.Tensor,
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor]:  # fmt: skip
        """The particles plus one wall node per (non-kinematic particle, wall) pair closer than R or crossed: at the
        particle's latest position moved onto the wall (clamped into the box), the same over the input window (a
        wall at rest), of the kinematic type. Graphs stay contiguous (the neighbour search needs a sorted batch);
        returns the new ``position_seq``, ``particle_type``, ``batch`` and the rows of the particles in them."""
        last = position_seq[:, -1]
        lower, upper = self.bounds[:, 0], self.bounds[:, 1]
        moving = particle_type != KINEMATIC_TYPE
        points, graphs = [], []
        for axis in range(last.shape[1]):
            sides = ((lower[axis], last[:, axis] - lower[axis]), (upper[axis], upper[axis] - last[:, axis]))
            for wall, distance in sides:
                near = moving & (distance < self.config.connectivity_radius)
                point = last[near].clone()
                point[:, axis] = wall
                points.append(torch.minimum(torch.maximum(point, lower), upper))
                graphs.append(batch[near])
        walls = torch.cat(points)
        seq = torch.cat([position_seq, walls[:, None].expand(-1, position_seq.shape[1], -1)])
        types = torch.cat([particle_type, torch.full_like(walls[:, 0], KINEMATIC_TYPE, dtype=particle_type.dtype)])
        graph = torch.cat([batch, *graphs])
        order = torch.argsort(graph, stable=True)
        rows = torch.empty_like(order)
        rows[order] = torch.arange(order.numel(), device=order.device)
        return seq[order], types[order], graph[order], rows[: position_seq.shape[0]]

    # ------------------------------------------------------------------ network
    def forward(
        self, position_seq: torch.Tensor, particle_type: torch.Tensor, batch: torch.Tensor,
        material: torch.Tensor | None = None, edge_index: torch.Tensor | None = None,
    ) -> torch.Tensor:  # fmt: skip
        """Normalised acceleration [N, D] of every particle."""
        if self.config.wall_nodes:
            if edge_index is not None:
                raise ValueError("edge_index given with model.wall_nodes=true: the graph must include the wall nodes, "
                                 "which forward builds")  # fmt: skip
            position_seq, particle_type, batch, rows = self.with_wall_nodes(position_seq, particle_type, batch)
            return self._network(position_seq, particle_type, batch, material, None)[rows]
        return self._network(position_seq, particle_type, batch, material, edge_index)

    def _network(
        self, position_seq: torch.Tensor, particle_type: torch.Tensor, batch: torch.Tensor,
        material: torch.Tensor | None, edge_index: torch.Tensor | None,
    ) -> torch.Tensor:  # fmt: skip
        last = position_seq[:, -1]
        if edge_index is None:
            edge_index = self.build_graph(last, batch)
        features = self.node_features(position_seq, particle_type, batch, material)
        # The node encoder stays float32 under autocast: the acceleration is a small difference of the input
        # velocities, which a bf16 input (8-bit mantissa) rounds away (cpu-scale model, median one-step relative
        # error 8-20 % -> 3-8 %; benchmarks/long_rollout.py). Its float32 output keeps the residual stream float32.
        with torch.autocast(features.device.type, enabled=False):
            x = self.node_encoder(features.float())
        e = self.edge_encoder(self.edge_features(last, edge_index))
        latent = self.process(x, edge_index, e, batch, material)
        # The decoder stays float32 as well: its output is the acceleration itself, which bf16 (3 significant
        # digits) would round; it works on nodes only, so this costs nothing measurable.
        with torch.autocast(features.device.type, enabled=False):
            return self.decoder(latent.float())

    def compile_blocks(self) -> None:
        """Run every interaction block under ``torch.compile`` (dynamic shapes: the edge count changes every step).

        Inductor fuses the blocks' element-wise work (bias, ReLU, casts, LayerNorm, residuals); it pays with
        bfloat16 autocast (cpu scale 1.6x -> 2x the concatenated float32 block, benchmarks/gns_speed.py) and costs
        ~10 s of compilation at the first step. Parameters and state_dict keys are unchanged (``Module.compile``).
        """
        for block in self.processor:
            block.compile(dynamic=True)

    def process(self, x: torch.Tensor, edge_index: torch.Tensor, e: torch.Tensor, batch: torch.Tensor,
                material: torch.Tensor | None) -> torch.Tensor:  # fmt: skip
        """The message-passing blocks (subclasses condition some of them, e.g. FiLM)."""
        for block in self.processor:
            x, e = block(x, edge_index, e)
        return x

    def next_positions(self, position_seq: torch.Tensor, normalised_acceleration: torch.Tensor) -> torch.Tensor:
        """Semi-implicit Euler in per-frame units: x' = x + v + a."""
        acceleration = normalised_acceleration * self.acc_std + self.acc_mean
        last = position_seq[:, -1]
        return last + (last - position_seq[:, -2]) + acceleration

    def predict_positions(
        self, position_seq: torch.Tensor, particle_type: torch.Tensor, batch: torch.Tensor,
        material: torch.Tensor | None = None,
    ) -> torch.Tensor:  # fmt: skip
        return self.next_positions(position_seq, self(position_seq, particle_type, batch, material))

    def target_acceleration(self, position_seq: torch.Tensor, target_position: torch.Tensor) -> torch.Tensor:
        """The normalised acceleration that takes position_seq to target_position (noise-corrected inputs)."""
        acceleration = target_position - 2.0 * position_seq[:, -1] + position_seq[:, -2]
        return (acceleration - self.acc_mean) / self.acc_std


def random_walk_noise(
    position_seq: torch.Tensor, particle_type: torch.Tensor, noise_std: float, generator: torch.Generator | None = None
) -> torch.Tensor:
    """Position noise [N, 6, D] from a random walk on the 5 velocities (the reference GNS training noise).

    Each velocity gets N(0, (noise_std / sqrt(5))^2) per step, accumulated, so the last velocity carries std
    ``noise_std``; the first position is left clean and kinematic particles get none.
    """
    n, length, dim = position_seq.shape
    num_velocities = length - 1
    step = torch.randn((n, num_velocities, dim), generator=generator, device=position_seq.device,
                       dtype=position_seq.dtype) * (noise_std / num_velocities**0.5)  # fmt: skip
    velocity_noise = torch.cumsum(step, dim=1)
    position_noise = torch.cat([torch.zeros_like(velocity_noise[:, :1]), torch.cumsum(velocity_noise, dim=1)], dim=1)
    return position_noise * (particle_type != KINEMATIC_TYPE)[:, None, None].to(position_noise.dtype)


def noisy_training_pair(
    model: GNS, position_seq: torch.Tensor, target_position: torch.Tensor, particle_type: torch.Tensor,
    generator: torch.Generator | None = None, noise: torch.Tensor | None = None,
) -> tuple[torch.Tensor, torch.Tensor]:  # fmt: skip
    """(noisy inputs, normalised target acceleration): the target is corrected for the noise on the last
    position, so the model learns to undo its own drift, as in the reference. ``noise``: position noise drawn
    by the caller (``random_walk_noise``), e.g. per sample from its own seed."""
    if noise is None:
        noise = random_walk_noise(position_seq, particle_type, model.config.noise_std, generator)
    noisy = position_seq + noise
    return noisy, model.target_acceleration(noisy, target_position + noise[:, -1])
