"""The GNS: parameter count, feature construction by hand, equivariance, noise statistics, overfitting."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from matgns.data.trajectory import KINEMATIC_TYPE, SAND_TYPE
from matgns.models.gns import GNS, GNSConfig, noisy_training_pair, random_walk_noise

META = {
    "dim": 2,
    "bounds": [[0.0, 1.0], [0.0, 1.0]],
    "vel_mean": [1e-4, -2e-4],
    "vel_std": [3e-4, 4e-4],
    "acc_mean": [1e-6, -2e-6],
    "acc_std": [2e-5, 3e-5],
}


def mlp_params(sizes: list[int], layer_norm: bool) -> int:
    linear = sum(a * b + b for a, b in zip(sizes[:-1], sizes[1:]))
    return linear + (2 * sizes[-1] if layer_norm else 0)


def test_parameter_count_matches_the_reference_formula():
    """2D reference sizes: node input 30, edge input 3, latent 128, 10 blocks -> 1,591,826 (about 1.59M)."""
    c = GNSConfig()
    model = GNS(c, META)
    latent, hidden = c.latent_dim, c.hidden_dim
    edge_mlp = mlp_params([3 * latent, hidden, hidden, latent], True)
    block = edge_mlp + mlp_params([2 * latent, hidden, hidden, latent], True)
    expected = (
        c.num_particle_types * c.type_embedding_dim
        + mlp_params([30, hidden, hidden, latent], True)
        + mlp_params([3, hidden, hidden, latent], True)
        + c.num_message_passing * block
        + mlp_params([latent, hidden, hidden, 2], False)
    )
    assert c.node_in_dim == 30 and c.edge_in_dim == 3
    assert sum(p.numel() for p in model.parameters()) == expected == 1_591_826


def test_each_block_exposes_three_linear_layers_of_its_edge_and_node_mlp():
    model = GNS(GNSConfig(), META)
    block = model.processor[0]
    assert len(block.edge_mlp.linears) == 3 and len(block.node_mlp.linears) == 3
    assert block.edge_mlp.linears[1].weight.shape == (128, 128) and block.node_mlp.linears[2].weight.shape == (128, 128)


def test_node_and_edge_features_by_hand():
    c = GNSConfig(connectivity_radius=0.05, type_embedding_dim=0)
    model = GNS(c, META)
    # One particle moving at constant velocity (0.001, -0.002) per frame, ending at (0.02, 0.97).
    v = torch.tensor([0.001, -0.002])
    last = torch.tensor([0.02, 0.97])
    seq = torch.stack([last - (5 - k) * v for k in range(6)])[None]
    feats = model.node_features(seq, torch.tensor([SAND_TYPE]), torch.zeros(1, dtype=torch.long))
    vel_std = torch.sqrt(torch.tensor(META["vel_std"]) ** 2 + c.noise_std**2)
    expected_v = ((v - torch.tensor(META["vel_mean"])) / vel_std).repeat(5)
    torch.testing.assert_close(feats[0, :10], expected_v, rtol=1e-4, atol=1e-4)  # float32 position differences
    # Distances to the walls / R, clipped: x 0.02/0.05 = 0.4 (lower), y lower 0.97/0.05 -> clipped 1,
    # upper x 0.98/0.05 -> 1, upper y 0.03/0.05 = 0.6.
    torch.testing.assert_close(feats[0, 10:], torch.tensor([0.4, 1.0, 1.0, 0.6]))
    # Edge from sender 1 to receiver 0: (x1 - x0) / R and its norm.
    pos = torch.tensor([[0.5, 0.5], [0.53, 0.54]])
    edge = model.edge_features(pos, torch.tensor([[1], [0]]))
    torch.testing.assert_close(edge, torch.tensor([[0.6, 0.8, 1.0]]))


def test_wall_features_vary_over_boundary_range_and_edges_still_over_r():
    """boundary_range widens the wall features only: a particle 0.023 m from the left wall reads 1 (no wall) with
    R = 0.0225 (the reference scaling), 0.46 with boundary_range = 0.05; edges stay / R; null means R."""
    seq = torch.tensor([0.023, 0.5]).repeat(6, 1)[None]
    types, batch = torch.tensor([SAND_TYPE]), torch.zeros(1, dtype=torch.long)
    reference = GNS(GNSConfig(connectivity_radius=0.0225, type_embedding_dim=0), META)
    wide = GNS(GNSConfig(connectivity_radius=0.0225, type_embedding_dim=0, boundary_range=0.05), META)
    torch.testing.assert_close(reference.node_features(seq, types, batch)[0, 10:], torch.tensor([1.0, 1.0, 1.0, 1.0]))
    torch.testing.assert_close(wide.node_features(seq, types, batch)[0, 10:], torch.tensor([0.46, 1.0, 1.0, 1.0]))
    pos = torch.tensor([[0.5, 0.5], [0.5135, 0.518]])
    torch.testing.assert_close(wide.edge_features(pos, torch.tensor([[1], [0]])), torch.tensor([[0.6, 0.8, 1.0]]))
    assert GNSConfig.from_dict({"connectivity_radius": 0.0225}).boundary_range is None  # older checkpoints: R
    with pytest.raises(ValueError, match=r"model.boundary_range=0.0 .*> 0 m, or null"):
        GNSConfig(boundary_range=0.0)


def test_model_is_permutation_equivariant():
    torch.manual_seed(0)
    c = GNSConfig(latent_dim=32, hidden_dim=32, num_message_passing=3, connectivity_radius=0.05)
    model = GNS(c, META).eval()
    n = 60
    last = torch.rand(n, 2) * 0.3 + 0.2
    seq = torch.stack([last - (5 - k) * 1e-3 * torch.randn(n, 2) for k in range(6)], dim=1)
    types = torch.full((n,), SAND_TYPE)
    batch = torch.zeros(n, dtype=torch.long)
    perm = torch.randperm(n)
    with torch.no_grad():
        out = model(seq, types, batch)
        out_perm = model(seq[perm], types[perm], batch)
    torch.testing.assert_close(out_perm, out[perm], atol=1e-5, rtol=1e-5)


def test_random_walk_noise_statistics():
    """Last velocity noise has std noise_std, the first position none, kinematic particles none."""
    n = 20000
    seq = torch.zeros(n, 6, 2)
    types = torch.full((n,), SAND_TYPE)
    types[:100] = KINEMATIC_TYPE
    noise = random_walk_noise(seq, types, 6.7e-4, torch.Generator().manual_seed(0))
    assert noise[:, 0].abs().max() == 0
    assert noise[:100].abs().max() == 0
    last_velocity = noise[100:, -1] - noise[100:, -2]
    assert last_velocity.std().item() == pytest.approx(6.7e-4, rel=0.02)
    first_velocity = noise[100:, 1] - noise[100:, 0]
    assert first_velocity.std().item() == pytest.approx(6.7e-4 / math.sqrt(5), rel=0.02)


def test_noise_corrected_target_keeps_the_true_next_velocity():
    """With the target shifted by the last-position noise, x_last_noisy + v_noisy + a equals target + noise."""
    c = GNSConfig(latent_dim=16, hidden_dim=16, num_message_passing=1)
    model = GNS(c, META)
    seq = torch.rand(50, 6, 2)
    target = torch.rand(50, 2)
    types = torch.full((50,), SAND_TYPE)
    gen = torch.Generator().manual_seed(1)
    noisy, target_acc = noisy_training_pair(model, seq, target, types, gen)
    noise_last = noisy[:, -1] - seq[:, -1]
    torch.testing.assert_close(model.next_positions(noisy, target_acc), target + noise_last, atol=1e-6, rtol=0)


def test_overfitting_one_short_trajectory_cuts_the_loss_tenfold():
    """A few hundred Adam steps on one 20-frame falling-and-spreading cloud: loss falls by >= 10x."""
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    n, frames = 80, 20
    x0 = rng.uniform(0.3, 0.5, size=(n, 2))
    t = np.arange(frames)[:, None, None]
    positions = torch.tensor(x0[None] + 1e-3 * t * np.array([0.2, -0.1]) - 0.5e-4 * t**2 * (x0[None] - 0.4),
                             dtype=torch.float32)  # fmt: skip
    meta = dict(META, vel_std=[2e-4, 2e-4], acc_std=[1e-5, 1e-5], vel_mean=[0.0, 0.0], acc_mean=[0.0, 0.0])
    model = GNS(GNSConfig(latent_dim=32, hidden_dim=32, num_message_passing=2, connectivity_radius=0.04,
                          noise_std=0.0), meta)  # fmt: skip
    seqs = torch.stack([positions[k : k + 6].transpose(0, 1) for k in range(frames - 6)])
    targets = positions[6:]
    types = torch.full((n,), SAND_TYPE)
    batch = torch.zeros(n, dtype=torch.long)
    edges = [model.build_graph(s[:, -1], batch) for s in seqs]
    opt = torch.optim.Adam(model.parameters(), lr=3e-3)

    def loss_at(k: int) -> torch.Tensor:
        pred = model(seqs[k], types, batch, edge_index=edges[k])
        return ((pred - model.target_acceleration(seqs[k], targets[k])) ** 2).mean()

    with torch.no_grad():
        first = float(sum(loss_at(k) for k in range(len(seqs))) / len(seqs))
    for step in range(300):
        opt.zero_grad()
        loss_at(step % len(seqs)).backward()
        opt.step()
    with torch.no_grad():
        last = float(sum(loss_at(k) for k in range(len(seqs))) / len(seqs))
    assert last < first / 10, (first, last)


def test_config_and_metadata_errors_name_the_key():
    with pytest.raises(ValueError, match="num_message_passing"):
        GNSConfig(num_message_passing=0)
    with pytest.raises(ValueError, match="unknown model key"):
        GNSConfig.from_dict({"latent": 3})
    with pytest.raises(ValueError, match="dim"):
        GNS(GNSConfig(dim=3), META)
    with pytest.raises(ValueError, match="material features of size 2"):
        model = GNS(GNSConfig(material_dim=2, num_message_passing=1, latent_dim=8, hidden_dim=8), META)
        seq = torch.rand(4, 6, 2)
        model.node_features(seq, torch.full((4,), SAND_TYPE), torch.zeros(4, dtype=torch.long), None)


def test_wall_nodes_sit_at_the_closest_wall_point_of_each_particle_near_or_past_a_wall():
    """R = 0.05: a particle 0.02 above the floor gets one node at (x, 0); one in the lower-left corner two; one
    0.01 below the floor a node on the floor inside the box; one in the middle none, nor does a kinematic one near
    the floor. Nodes are at rest over the window, kinematic, of their particle's graph; graphs stay contiguous."""
    model = GNS(GNSConfig(connectivity_radius=0.05, wall_nodes=True), META)
    last = torch.tensor([[0.5, 0.02], [0.01, 0.03], [0.3, -0.01], [0.5, 0.5], [0.7, 0.01]])
    seq = last[:, None].repeat(1, 6, 1)
    types = torch.tensor([SAND_TYPE] * 4 + [KINEMATIC_TYPE])
    batch = torch.tensor([0, 0, 1, 1, 1])
    out_seq, out_types, out_batch, rows = model.with_wall_nodes(seq, types, batch)
    torch.testing.assert_close(out_seq[rows], seq)
    assert torch.equal(out_types[rows], types) and torch.equal(out_batch[rows], batch)
    assert torch.all(out_batch[1:] >= out_batch[:-1])
    walls = torch.ones(len(out_seq), dtype=torch.bool)
    walls[rows] = False
    points, graphs = out_seq[walls, -1], out_batch[walls]
    nodes = {(round(float(p[0]), 3), round(float(p[1]), 3), int(g)) for p, g in zip(points, graphs)}
    assert nodes == {(0.5, 0.0, 0), (0.0, 0.03, 0), (0.01, 0.0, 0), (0.3, 0.0, 1)}
    assert torch.all(out_types[walls] == KINEMATIC_TYPE)
    assert torch.equal(out_seq[walls], out_seq[walls][:, -1:].expand(-1, 6, -1))  # at rest


def test_wall_nodes_change_only_what_particles_near_a_wall_see_and_never_cross_graphs():
    """The same weights with and without wall nodes: identical accelerations for a cloud far from every wall,
    different ones for the same cloud near the floor; and a graph's accelerations do not depend on the graph
    batched with it."""
    torch.manual_seed(0)
    plain = GNS(GNSConfig(latent_dim=16, hidden_dim=16, num_message_passing=2, connectivity_radius=0.05), META)
    walled = GNS(GNSConfig(latent_dim=16, hidden_dim=16, num_message_passing=2, connectivity_radius=0.05,
                           wall_nodes=True), META)  # fmt: skip
    walled.load_state_dict(plain.state_dict())
    cloud = torch.tensor([0.5, 0.5]) + 0.03 * torch.rand(12, 2)
    seq = cloud[:, None] + 1e-4 * torch.arange(6.0)[None, :, None]
    types = torch.full((12,), SAND_TYPE)
    one = torch.zeros(12, dtype=torch.long)
    with torch.no_grad():
        torch.testing.assert_close(walled(seq, types, one), plain(seq, types, one))
        low = seq - torch.tensor([0.0, 0.49])
        assert not torch.allclose(walled(low, types, one), plain(low, types, one))
        both = walled(torch.cat([low, seq]), torch.cat([types, types]), torch.cat([one, one + 1]))
        torch.testing.assert_close(both[:12], walled(low, types, one), rtol=1e-5, atol=1e-6)
        torch.testing.assert_close(both[12:], walled(seq, types, one), rtol=1e-5, atol=1e-6)
    with pytest.raises(ValueError, match="wall_nodes"):
        walled(seq, types, one, edge_index=torch.zeros(2, 1, dtype=torch.long))
