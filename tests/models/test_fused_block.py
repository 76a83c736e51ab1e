"""The factorised interaction block computes the paper's concatenated block: forward, gradients, FiLM, compiled,
and checkpoints written before the change (tolerances: float64 1e-12, float32 round-off as stated per test)."""

from __future__ import annotations

from pathlib import Path

import pytest
import torch

from matgns.lit import GNSModule
from matgns.models.film import FiLMConditioner, FiLMConfig
from matgns.models.gns import InteractionBlock
from matgns.models.reference import concatenated_block_forward

GOLDEN = Path(__file__).with_name("golden") / "pre_factorisation.pt"


def random_graph(nodes: int, edges: int, latent: int, dtype: torch.dtype, seed: int):
    """Random latents and a random edge list sorted by receiver (as radius_graph gives), some nodes isolated."""
    g = torch.Generator().manual_seed(seed)
    senders = torch.randint(0, nodes, (edges,), generator=g)
    receivers = torch.randint(0, max(1, nodes - 3), (edges,), generator=g)  # the last 3 nodes receive nothing
    order = torch.argsort(receivers * nodes + senders)
    edge_index = torch.stack([senders[order], receivers[order]])
    x = torch.randn((nodes, latent), generator=g, dtype=dtype, requires_grad=True)
    e = torch.randn((edges, latent), generator=g, dtype=dtype, requires_grad=True)
    return x, edge_index, e


def forward_and_gradients(block, forward, x, edge_index, e, **kwargs):
    block.zero_grad()
    x, e = x.detach().clone().requires_grad_(True), e.detach().clone().requires_grad_(True)
    x_out, e_out = forward(x, edge_index, e, **kwargs)
    weights = torch.linspace(-1.0, 1.0, x_out.numel(), dtype=x_out.dtype).view_as(x_out)
    ((x_out * weights).sum() + (e_out**2).sum()).backward()
    grads = {name: p.grad.clone() for name, p in block.named_parameters()}
    return x_out.detach(), e_out.detach(), x.grad, e.grad, grads


def assert_same(fast, plain, tol: float) -> None:
    """Every output and gradient tensor within ``tol`` of the plain one, relative to its largest entry (gradients
    are sums over thousands of edges, so an element-wise relative test would fail on near-zero entries)."""
    assert fast[4].keys() == plain[4].keys()
    pairs = list(zip(("x'", "e'", "dx", "de"), fast[:4], plain[:4])) + [(k, fast[4][k], plain[4][k]) for k in plain[4]]
    for name, a, b in pairs:
        scale = float(b.abs().max()) if b.numel() else 0.0  # 0: no edges, so the edge MLP gets no gradient
        torch.testing.assert_close(a, b, rtol=0, atol=tol * scale, msg=name)


@pytest.mark.parametrize(("nodes", "edges", "latent", "hidden", "layers"),
                         [(7, 0, 4, 4, 1), (30, 200, 8, 8, 2), (64, 900, 16, 12, 3)])  # fmt: skip
def test_factorised_block_equals_the_concatenated_block_in_float64(nodes, edges, latent, hidden, layers):
    """The algebra is exact: in float64 forward and every gradient agree to 1e-12 (0 edges included)."""
    torch.manual_seed(nodes)
    block = InteractionBlock(latent, hidden, layers).double()
    x, edge_index, e = random_graph(nodes, edges, latent, torch.float64, seed=edges)
    fast = forward_and_gradients(block, block, x, edge_index, e)
    plain = forward_and_gradients(block, lambda *a: concatenated_block_forward(block, *a), x, edge_index, e)
    assert_same(fast, plain, 1e-12)


def test_factorised_block_equals_the_concatenated_block_in_float32():
    """Float32 differs by summation order only: 1e-5 of each tensor's largest entry."""
    torch.manual_seed(0)
    block = InteractionBlock(64, 64, 2)
    x, edge_index, e = random_graph(400, 4000, 64, torch.float32, seed=1)
    fast = forward_and_gradients(block, block, x, edge_index, e)
    plain = forward_and_gradients(block, lambda *a: concatenated_block_forward(block, *a), x, edge_index, e)
    assert_same(fast, plain, 1e-5)


def test_film_modulated_factorised_block_equals_the_concatenated_block():
    """FiLM modulates layers 2 and 3 of both MLPs: the factorised layer 1 leaves that unchanged (float64, 1e-12)."""
    torch.manual_seed(3)
    latent = 8
    block = InteractionBlock(latent, latent, 2).double()
    film = FiLMConditioner(latent, FiLMConfig(cond_hidden=6, film_hidden=6)).double()
    with torch.no_grad():  # off the identity init, so the modulation is not a no-op
        for p in film.parameters():
            p.add_(0.3 * torch.randn_like(p))
    x, edge_index, e = random_graph(25, 150, latent, torch.float64, seed=4)
    cond = film.gates(torch.rand(25, 1, dtype=torch.float64)).detach()
    fast = forward_and_gradients(block, block, x, edge_index, e, film=film, cond=cond)
    plain = forward_and_gradients(block, lambda *a, **k: concatenated_block_forward(block, *a, **k), x, edge_index, e,
                                  film=film, cond=cond)  # fmt: skip
    assert_same(fast, plain, 1e-12)
    bare = forward_and_gradients(block, block, x, edge_index, e)
    assert not torch.allclose(bare[1], fast[1])  # the conditioning really acted


def test_compiled_block_agrees_with_eager():
    """``torch.compile`` (the benchmark's compiled mode) computes the same block: 1e-5 relative in float32,
    over two edge counts (dynamic shapes)."""
    torch.manual_seed(5)
    block = InteractionBlock(8, 8, 2)
    compiled = torch.compile(block.forward, dynamic=True)
    for edges in (120, 97):
        x, edge_index, e = random_graph(20, edges, 8, torch.float32, seed=edges)
        assert_same(forward_and_gradients(block, compiled, x, edge_index, e),
                    forward_and_gradients(block, block, x, edge_index, e), 1e-5)  # fmt: skip


@pytest.mark.parametrize("method", ["gns", "film"])
def test_checkpoint_written_before_the_factorised_block_predicts_the_same(method):
    """``golden/pre_factorisation.pt`` was written by the concatenated block (see its make_golden.py): today's
    code loads the checkpoint unchanged and gives its predictions to 1e-6 (|a| ~ 0.5) and its gradients to 1e-5
    relative of each tensor's largest entry."""
    record = torch.load(GOLDEN, weights_only=True)[method]
    checkpoint = record["checkpoint"]
    module = GNSModule(**checkpoint["hyper_parameters"])
    module.load_state_dict(checkpoint["state_dict"], strict=True)
    for p in module.parameters():
        p.requires_grad_(True)
    x = record["inputs"]
    out = module.gns(x["position_seq"], x["particle_type"], x["batch"], x["material"] if method == "film" else None)
    (out**2).sum().backward()
    torch.testing.assert_close(out, record["prediction"], rtol=0, atol=1e-6)
    for name, p in module.named_parameters():
        scale = float(record["gradients"][name].abs().max())
        torch.testing.assert_close(p.grad, record["gradients"][name], rtol=0, atol=1e-5 * scale + 1e-12, msg=name)


def test_compiled_film_block_agrees_with_eager():
    """FiLM training compiles its conditioned blocks too (``model.compile``): same outputs and gradients."""
    torch.manual_seed(6)
    block = InteractionBlock(8, 8, 2)
    film = FiLMConditioner(8, FiLMConfig(cond_hidden=6, film_hidden=6))
    with torch.no_grad():
        for p in film.parameters():
            p.add_(0.3 * torch.randn_like(p))
    x, edge_index, e = random_graph(20, 110, 8, torch.float32, seed=7)
    cond = film.gates(torch.rand(20, 1)).detach()
    compiled = torch.compile(block.forward, dynamic=True)
    assert_same(forward_and_gradients(block, compiled, x, edge_index, e, film=film, cond=cond),
                forward_and_gradients(block, block, x, edge_index, e, film=film, cond=cond), 1e-5)  # fmt: skip
