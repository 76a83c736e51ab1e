"""radius_graph against an independent all-pairs reference, for every back end."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import torch

from matgns.graph import METHODS, radius_graph

SEARCH = ("kdtree", "cell", "brute")  # every back end; "auto" resolves to kdtree on CPU


def reference(pos: torch.Tensor, r: float, batch: torch.Tensor | None, loop: bool) -> torch.Tensor:
    """Brute force (torch.cdist on float64 for the candidates, the documented d2 < r**2 test at the boundary)."""
    x = pos.detach().to(torch.float64)
    n = x.shape[0]
    b = torch.zeros(n, dtype=torch.long) if batch is None else batch
    # d2 exactly as documented: per-dimension squared differences summed in order, in float64
    d2 = torch.zeros(n, n, dtype=torch.float64)
    for k in range(x.shape[1]):
        diff = x[:, None, k] - x[None, :, k]
        d2 += diff * diff
    # cross-check the hand-rolled d2 against cdist away from the boundary
    dist = torch.cdist(x, x, compute_mode="donot_use_mm_for_euclid_dist")
    far = (dist - r).abs() > 1e-9
    assert torch.equal((d2 < r * r)[far], (dist < r)[far])
    adj = (d2 < r * r) & (b[:, None] == b[None, :])  # adj[i, j]: edge j -> i
    if not loop:
        adj.fill_diagonal_(False)
    recv, send = adj.nonzero(as_tuple=True)  # row-major: sorted by receiver, then sender
    return torch.stack([send, recv])


def random_batch(sizes: list[int], dim: int, seed: int, ids: list[int] | None = None):
    g = torch.Generator().manual_seed(seed)
    pos = torch.rand(sum(sizes), dim, generator=g)
    ids = list(range(len(sizes))) if ids is None else ids
    batch = torch.repeat_interleave(torch.tensor(ids), torch.tensor(sizes))
    return pos, batch


@pytest.mark.parametrize("method", SEARCH)
@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("radius", [0.03, 0.1, 0.25])
def test_single_graph_matches_brute_force(method, dim, radius):
    pos, _ = random_batch([400], dim, seed=dim)
    for loop in (True, False):
        out = radius_graph(pos, radius, loop=loop, method=method, max_num_neighbors=None)
        assert out.dtype == torch.int64 and out.shape[0] == 2
        assert torch.equal(out, reference(pos, radius, None, loop))


@pytest.mark.parametrize("method", SEARCH)
@pytest.mark.parametrize("dim", [2, 3])
def test_batched_graphs_of_different_sizes(method, dim):
    # graph ids skip 2 and 4 (empty graphs), graph 3 has a single particle
    sizes, ids = [150, 37, 1, 260, 2], [0, 1, 3, 5, 6]
    pos, batch = random_batch(sizes, dim, seed=10 + dim, ids=ids)
    for loop in (True, False):
        out = radius_graph(pos, 0.15, batch, loop=loop, method=method, max_num_neighbors=None)
        assert torch.equal(out, reference(pos, 0.15, batch, loop))
        assert torch.equal(batch[out[0]], batch[out[1]])  # no edge between graphs
    lone = 150 + 37  # the single-particle graph: its self loop only
    out = radius_graph(pos, 0.15, batch, method=method)
    assert out[:, (out[0] == lone) | (out[1] == lone)].tolist() == [[lone], [lone]]


@pytest.mark.parametrize("method", SEARCH)
def test_overlapping_graphs_do_not_mix(method):
    pos = torch.rand(100, 2, generator=torch.Generator().manual_seed(3))
    pos = torch.cat([pos, pos])  # two graphs on top of each other
    batch = torch.repeat_interleave(torch.tensor([0, 1]), 100)
    out = radius_graph(pos, 0.2, batch, method=method, max_num_neighbors=None)
    assert torch.equal(out, reference(pos, 0.2, batch, True))
    one = radius_graph(pos[:100], 0.2, method=method, max_num_neighbors=None)
    assert torch.equal(out, torch.cat([one, one + 100], dim=1))


def test_all_methods_agree_and_are_deterministic():
    pos, batch = random_batch([500, 300, 700], 2, seed=7)
    pos = pos.to(torch.float32)
    outs = [radius_graph(pos, 0.05, batch, method=m) for m in METHODS]
    for out in outs[1:]:
        assert torch.equal(out, outs[0])
    assert torch.equal(radius_graph(pos, 0.05, batch), outs[0])
    # sorted by receiver then sender, no duplicates
    key = outs[0][1] * pos.shape[0] + outs[0][0]
    assert bool((key[1:] > key[:-1]).all())
    # permuting the particles inside a graph permutes the edges, nothing else
    perm = torch.cat([torch.randperm(500), 500 + torch.randperm(300), 800 + torch.randperm(700)])
    out_p = radius_graph(pos[perm], 0.05, batch, method="cell")
    mapped = perm[out_p]
    assert torch.equal(reference(pos, 0.05, batch, True), outs[0])
    assert sorted(map(tuple, mapped.T.tolist())) == sorted(map(tuple, outs[0].T.tolist()))


@pytest.mark.parametrize("method", SEARCH)
def test_boundary_pairs_at_exactly_r_are_excluded(method):
    # lattice of spacing r (exact binary fractions): axis neighbours at distance exactly r, diagonal at r*sqrt(2)
    r = 0.25
    g = torch.arange(5, dtype=torch.float64) * r
    pos = torch.stack(torch.meshgrid(g, g, indexing="ij"), dim=-1).reshape(-1, 2)
    out = radius_graph(pos, r, method=method)
    assert torch.equal(out, torch.arange(25).repeat(2, 1))  # self loops only
    out = radius_graph(pos, r * (1 + 1e-12), method=method)  # just above: the 4 axis neighbours join
    degree = torch.bincount(out[1], minlength=25)
    assert degree.reshape(5, 5)[2, 2] == 5 and degree.reshape(5, 5)[0, 0] == 3
    assert torch.equal(out, reference(pos, r * (1 + 1e-12), None, True))


@pytest.mark.parametrize("method", SEARCH)
def test_cap_keeps_nearest_and_warns_once(method):
    pos, batch = random_batch([300, 200], 2, seed=5)
    full = radius_graph(pos, 0.3, batch, method=method, max_num_neighbors=None)
    max_degree = int(torch.bincount(full[1]).max())
    cap = 12
    assert max_degree > cap
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        out = radius_graph(pos, 0.3, batch, method=method, max_num_neighbors=cap)
    assert len(caught) == 1 and issubclass(caught[0].category, UserWarning)
    message = str(caught[0].message)
    assert f"{max_degree} neighbours" in message and f"max_num_neighbors={cap}" in message
    assert caught[0].filename == __file__  # points at the caller
    degree = torch.bincount(out[1], minlength=500)
    assert int(degree.max()) == cap
    assert torch.equal(degree, torch.bincount(full[1], minlength=500).clamp(max=cap))
    # the kept edges are a subset, sorted, and are the nearest (self loop always kept)
    x = pos.to(torch.float64)
    assert set(map(tuple, out.T.tolist())) <= set(map(tuple, full.T.tolist()))
    assert bool((out[1][1:] * 500 + out[0][1:] > out[1][:-1] * 500 + out[0][:-1]).all())
    for i in torch.nonzero(torch.bincount(full[1]) > cap)[:20, 0].tolist():
        senders = full[0][full[1] == i]
        d2 = ((x[senders] - x[i]) ** 2).sum(1)
        kept = out[0][out[1] == i]
        assert i in kept.tolist()
        assert float(((x[kept] - x[i]) ** 2).sum(1).max()) <= float(torch.sort(d2).values[cap - 1])
    # same answer from every back end
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assert torch.equal(out, radius_graph(pos, 0.3, batch, method="brute", max_num_neighbors=cap))


def test_cap_ties_broken_by_lower_sender():
    # receiver 0 at the centre of a square: 4 senders at the same distance, cap 3 keeps self + senders 1, 2
    pos = torch.tensor([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]])
    for method in SEARCH:
        with pytest.warns(UserWarning, match="max_num_neighbors=3"):
            out = radius_graph(pos, 1.5, method=method, max_num_neighbors=3)
        assert out[0][out[1] == 0].tolist() == [0, 1, 2]


def test_no_warning_at_or_below_cap():
    pos, _ = random_batch([200], 2, seed=1)
    full = radius_graph(pos, 0.2, max_num_neighbors=None)
    max_degree = int(torch.bincount(full[1]).max())
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        out = radius_graph(pos, 0.2, max_num_neighbors=max_degree)
        out_cell = radius_graph(pos, 0.2, max_num_neighbors=max_degree, method="cell")
    assert torch.equal(out, full) and torch.equal(out_cell, full)


@pytest.mark.parametrize("method", METHODS)
def test_empty_and_tiny_inputs(method):
    out = radius_graph(torch.empty(0, 2), 0.1, method=method)
    assert out.shape == (2, 0) and out.dtype == torch.int64
    out = radius_graph(torch.empty(0, 3), 0.1, torch.empty(0, dtype=torch.long), method=method)
    assert out.shape == (2, 0)
    assert radius_graph(torch.zeros(1, 2), 0.1, method=method).tolist() == [[0], [0]]
    assert radius_graph(torch.zeros(1, 2), 0.1, loop=False, method=method).shape == (2, 0)
    # coincident particles are neighbours
    assert radius_graph(torch.zeros(2, 3), 0.1, loop=False, method=method).tolist() == [[1, 0], [0, 1]]


def test_dtypes_and_autograd_untouched():
    pos64, _ = random_batch([300], 2, seed=2)
    pos32 = pos64.to(torch.float32)
    for method in SEARCH:
        assert torch.equal(radius_graph(pos32, 0.1, method=method), reference(pos32, 0.1, None, True))
    w = torch.ones(3, requires_grad=True)
    leaf = pos32.clone().requires_grad_(True)
    out = radius_graph(leaf, 0.1)
    assert not out.requires_grad
    (leaf.sum() * w.sum()).backward()  # the graph of other tensors still works
    assert leaf.grad is not None and w.grad is not None
    # batch of another integer dtype is accepted
    assert torch.equal(radius_graph(pos32, 0.1, torch.zeros(300, dtype=torch.int32)), radius_graph(pos32, 0.1))


def test_far_from_origin():
    # far from the origin (float64 positions) the cell keys and the kd-tree still agree with the reference
    pos, batch = random_batch([200, 200], 2, seed=9)
    pos = pos.to(torch.float64) * 10 + torch.tensor([1e4, -3e3], dtype=torch.float64)
    for method in SEARCH:
        assert torch.equal(radius_graph(pos, 0.9, batch, method=method), reference(pos, 0.9, batch, True))


@pytest.mark.skipif(not torch.cuda.is_available(), reason="needs CUDA")
def test_cuda_cell_matches_cpu():
    pos, batch = random_batch([3000, 1000, 20], 3, seed=4)
    cpu = radius_graph(pos, 0.08, batch, method="kdtree")
    out = radius_graph(pos.cuda(), 0.08, batch.cuda())
    assert out.device.type == "cuda" and torch.equal(out.cpu(), cpu)


# ---------------------------------------------------------------------------------------------------------------
# errors


def test_error_messages():
    pos = torch.rand(10, 2)
    with pytest.raises(ValueError, match=r"unknown method 'fast'; allowed: 'auto', 'kdtree', 'cell', 'brute'"):
        radius_graph(pos, 0.1, method="fast")
    bad = pos.clone()
    bad[2, 0] = float("nan")
    bad[2, 1] = float("inf")
    bad[7, 1] = -float("inf")
    with pytest.raises(ValueError, match=r"3 non-finite value\(s\) \(NaN/inf\) in 2 of 10 particle"):
        radius_graph(bad, 0.1)
    for r in (0.0, -1.0, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="radius must be finite and > 0"):
            radius_graph(pos, r)
    with pytest.raises(ValueError, match="radius must be a real number"):
        radius_graph(pos, "0.1")
    with pytest.raises(ValueError, match=r"batch must have shape \[N\] = \[10\]"):
        radius_graph(pos, 0.1, torch.zeros(9, dtype=torch.long))
    with pytest.raises(ValueError, match=r"batch must be sorted.*batch\[4\] = 1 > batch\[5\] = 0"):
        radius_graph(pos, 0.1, torch.tensor([0, 0, 0, 1, 1, 0, 1, 1, 1, 1]))
    with pytest.raises(ValueError, match="batch ids must be >= 0"):
        radius_graph(pos, 0.1, torch.full((10,), -1))
    with pytest.raises(ValueError, match="batch must be an integer tensor"):
        radius_graph(pos, 0.1, torch.zeros(10))
    with pytest.raises(ValueError, match=r"shape \[N, D\] with D in 1..3"):
        radius_graph(torch.rand(10, 4), 0.1)
    with pytest.raises(ValueError, match=r"shape \[N, D\]"):
        radius_graph(torch.rand(10), 0.1)
    with pytest.raises(ValueError, match="floating point"):
        radius_graph(torch.zeros(10, 2, dtype=torch.long), 0.1)
    with pytest.raises(ValueError, match="max_num_neighbors must be an int >= 1 or None"):
        radius_graph(pos, 0.1, max_num_neighbors=0)
    with pytest.raises(ValueError, match="positions must be a torch.Tensor"):
        radius_graph(np.zeros((3, 2)), 0.1)
    with pytest.raises(ValueError, match="overflows int64 keys.*method='kdtree'"):
        radius_graph(torch.tensor([[0.0, 0.0, 0.0], [1e7, 1e7, 1e7]], dtype=torch.float64), 1e-3, method="cell")
