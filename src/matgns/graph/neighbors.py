"""Radius-graph neighbour search for batches of 1-3-D particle sets, without torch-cluster / pyg-lib.

:func:`radius_graph` builds the connectivity a graph network simulator rebuilds every step: an edge
``j -> i`` for every pair of particles of the same graph closer than ``radius``. Four interchangeable back ends
give the *same* output (same edges, same order):

``"kdtree"``
    ``scipy.spatial.cKDTree.query_pairs`` per graph, on the host (the fastest CPU path).
``"cell"``
    a pure-torch cell list (sort-based grid hashing): no host round trip of data on CUDA, and testable on CPU.
``"brute"``
    all pairs per graph, in row chunks; for tests and small ``N`` only.
``"auto"`` (default)
    ``"cell"`` for CUDA tensors, ``"kdtree"`` otherwise.

Semantics, shared by all back ends
----------------------------------
* Edge ``j -> i`` (``edge_index[0] = j`` sender, ``edge_index[1] = i`` receiver) iff ``batch[i] == batch[j]``
  and ``d2 < radius**2`` *strictly*, where ``d2 = sum_k (x_i[k] - x_j[k])**2`` is evaluated in float64
  (dimension by dimension, in order) from the positions cast to float64. A pair exactly at distance ``radius`` is
  **not** connected. (torch-cluster's CUDA kernel also tests ``dist < r*r``; its CPU nanoflann path is ``<=``.)
* Self loops ``i -> i`` when ``loop=True`` (they count towards ``max_num_neighbors``).
* Edges are sorted by receiver, then sender: the output is deterministic and identical across back ends.
* At most ``max_num_neighbors`` edges per receiver: when a receiver has more, the nearest are kept (ties broken
  by the lower sender index, so the self loop is always kept) and one ``UserWarning`` per call names the largest
  count found and the cap. (The reference GNS uses torch-cluster's cap of 128 silently.)
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import torch

__all__ = ["METHODS", "radius_graph"]

METHODS = ("auto", "kdtree", "cell", "brute")

# Cells are a hair larger than the radius, so float64 rounding in the cell coordinates can never separate two
# particles closer than ``radius`` by more than one cell.
_CELL_PAD = 1.0 + 1e-6
# The k-d tree is queried a hair beyond the radius; the exact ``d2 < r**2`` test is then applied by us.
_KDTREE_PAD = 1.0 + 1e-9
_BRUTE_CHUNK = 1 << 22  # receiver x sender pairs per brute-force chunk (~32 MB of float64)
_MAX_KEY = 1 << 62


def radius_graph(
    positions: torch.Tensor,
    radius: float,
    batch: torch.Tensor | None = None,
    *,
    loop: bool = True,
    max_num_neighbors: int | None = 128,
    method: str = "auto",
) -> torch.Tensor:
    """Edges between particles of the same graph closer than ``radius`` (see the module docstring for semantics).

    Args:
        positions: ``[N, D]`` floating-point positions, ``D`` in 1..3 (2 or 3 in practice); any device.
        radius: connectivity radius ``> 0``; pairs at exactly ``radius`` are not connected (strict ``<``).
        batch: ``[N]`` integer graph id of each particle, non-decreasing (graphs stored one after another, ids
            may skip: a skipped id is an empty graph). ``None``: one graph. Moved to ``positions.device``.
        loop: include the self loop ``i -> i`` of every particle.
        max_num_neighbors: cap on the edges per receiver (self loop included), keeping the nearest; ``None``
            disables the cap. Exceeding it emits one warning per call.
        method: ``"auto"`` | ``"kdtree"`` | ``"cell"`` | ``"brute"``; all give identical output.

    Returns:
        ``edge_index``: ``[2, E]`` int64 on ``positions.device``; row 0 senders ``j``, row 1 receivers ``i``,
        sorted by receiver then sender. Never requires grad.

    Raises:
        ValueError: on a bad shape, dtype, radius, cap, method, non-finite positions, or a batch vector of the
            wrong length, not integer, negative or not sorted.
    """
    pos, batch, r, cap = _validate(positions, radius, batch, loop, max_num_neighbors, method)
    device = positions.device
    n = pos.shape[0]
    if n == 0:
        return torch.empty(2, 0, dtype=torch.long, device=device)
    if method == "auto":
        method = "cell" if device.type == "cuda" else "kdtree"
    with torch.no_grad():
        if method == "kdtree":
            recv, send, d2 = _kdtree_pairs(pos, batch, r)
            recv, send, d2 = (torch.from_numpy(a) for a in (recv, send, d2))
        elif method == "cell":
            recv, send, d2 = _cell_pairs(pos.to(torch.float64), batch, r)
        else:
            recv, send, d2 = _brute_pairs(pos.to(torch.float64), batch, r)
        edge_index = _finalize(recv, send, d2, n, loop, cap)
    return edge_index.to(device)


# ----------------------------------------------------------------------------------------------------------------
# validation


def _validate(positions, radius, batch, loop, max_num_neighbors, method):
    if method not in METHODS:
        raise ValueError(f"radius_graph: unknown method {method!r}; allowed: {', '.join(map(repr, METHODS))}")
    if not isinstance(positions, torch.Tensor):
        raise ValueError(f"radius_graph: positions must be a torch.Tensor, got {type(positions).__name__}")
    if positions.dim() != 2 or not 1 <= positions.shape[1] <= 3:
        raise ValueError(f"radius_graph: positions must have shape [N, D] with D in 1..3, got {tuple(positions.shape)}")
    if not positions.dtype.is_floating_point:
        raise ValueError(f"radius_graph: positions must be floating point, got {positions.dtype}")
    pos = positions.detach()
    n = pos.shape[0]
    if n:
        finite = torch.isfinite(pos)
        if not bool(finite.all()):
            bad_values = int((~finite).sum())
            bad_rows = int((~finite.all(dim=1)).sum())
            raise ValueError(
                f"radius_graph: positions contain {bad_values} non-finite value(s) (NaN/inf) in {bad_rows} of {n} "
                "particle(s)"
            )
    if isinstance(radius, torch.Tensor):
        if radius.numel() != 1:
            raise ValueError(f"radius_graph: radius must be a scalar, got a tensor of shape {tuple(radius.shape)}")
        radius = radius.item()
    if isinstance(radius, bool) or not isinstance(radius, int | float):
        raise ValueError(f"radius_graph: radius must be a real number, got {type(radius).__name__}")
    r = float(radius)
    if not math.isfinite(r) or r <= 0.0:
        raise ValueError(f"radius_graph: radius must be finite and > 0, got {radius!r}")
    if not isinstance(loop, bool):
        raise ValueError(f"radius_graph: loop must be a bool, got {type(loop).__name__}")
    cap = max_num_neighbors
    if cap is not None:
        if isinstance(cap, bool) or not isinstance(cap, int) or cap < 1:
            raise ValueError(f"radius_graph: max_num_neighbors must be an int >= 1 or None, got {cap!r}")
    if batch is not None:
        if not isinstance(batch, torch.Tensor):
            raise ValueError(f"radius_graph: batch must be a torch.Tensor or None, got {type(batch).__name__}")
        if batch.dim() != 1 or batch.shape[0] != n:
            raise ValueError(
                f"radius_graph: batch must have shape [N] = [{n}] to match positions, got {tuple(batch.shape)}"
            )
        if batch.dtype.is_floating_point or batch.dtype.is_complex or batch.dtype == torch.bool:
            raise ValueError(f"radius_graph: batch must be an integer tensor, got {batch.dtype}")
        batch = batch.detach().to(device=pos.device, dtype=torch.long)
        if n:
            if int(batch[0]) < 0:
                raise ValueError(f"radius_graph: batch ids must be >= 0, got {int(batch[0])}")
            decreasing = batch[1:] < batch[:-1]
            if bool(decreasing.any()):
                k = int(decreasing.nonzero()[0, 0])
                raise ValueError(
                    "radius_graph: batch must be sorted (non-decreasing, graphs stored contiguously); "
                    f"batch[{k}] = {int(batch[k])} > batch[{k + 1}] = {int(batch[k + 1])} "
                    f"({int(decreasing.sum())} descent(s))"
                )
    return pos, batch, r, cap


def _graph_ranges(batch: torch.Tensor | None, n: int) -> list[tuple[int, int]]:
    """``[(start, stop), ...]`` of the non-empty graphs, in order."""
    if batch is None:
        return [(0, n)]
    _, counts = torch.unique_consecutive(batch, return_counts=True)
    stops = torch.cumsum(counts, 0).tolist()
    return list(zip([0, *stops[:-1]], stops))


# ----------------------------------------------------------------------------------------------------------------
# back ends: each returns (receivers, senders, d2) of all pairs with d2 < r**2 *including* self pairs, any order


def _kdtree_pairs(pos: torch.Tensor, batch: torch.Tensor | None, r: float):
    from scipy.spatial import cKDTree

    x = pos.cpu().to(torch.float64).numpy()
    n = x.shape[0]
    r2 = r * r
    lo, hi = [], []
    for start, stop in _graph_ranges(batch if batch is None else batch.cpu(), n):
        if stop - start < 2:
            continue
        tree = cKDTree(x[start:stop], leafsize=16, compact_nodes=False, balanced_tree=False)
        pairs = tree.query_pairs(r * _KDTREE_PAD, output_type="ndarray")
        if pairs.size:
            pairs += start
            lo.append(pairs[:, 0])
            hi.append(pairs[:, 1])
    i = np.concatenate(lo) if lo else np.empty(0, dtype=np.int64)
    j = np.concatenate(hi) if hi else np.empty(0, dtype=np.int64)
    i, j = i.astype(np.int64, copy=False), j.astype(np.int64, copy=False)
    d2 = _sq_dist_np(x, i, j)
    keep = d2 < r2
    if not keep.all():
        i, j, d2 = i[keep], j[keep], d2[keep]
    self_idx = np.arange(n, dtype=np.int64)
    recv = np.concatenate([i, j, self_idx])
    send = np.concatenate([j, i, self_idx])
    d2 = np.concatenate([d2, d2, np.zeros(n)])
    return recv, send, d2


def _sq_dist_np(x: np.ndarray, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    cols = np.ascontiguousarray(x.T)  # 1-D gathers per dimension are much faster than row gathers x[i]
    diff = cols[0][i] - cols[0][j]
    d2 = diff * diff
    for k in range(1, x.shape[1]):  # same per-dimension order as _sq_dist_torch: bit-identical d2
        diff = cols[k][i] - cols[k][j]
        d2 += diff * diff
    return d2


def _sq_dist_torch(x: torch.Tensor, i: torch.Tensor, j: torch.Tensor) -> torch.Tensor:
    diff = x[i] - x[j]
    d2 = diff[:, 0] * diff[:, 0]
    for k in range(1, x.shape[1]):
        d2 += diff[:, k] * diff[:, k]
    return d2


def _cell_pairs(x: torch.Tensor, batch: torch.Tensor | None, r: float):
    """Cell list: cells of side ~``r`` keyed by (graph id, cell coords); candidates from the 3**D cells around."""
    n, dim = x.shape
    device = x.device
    cell = r * _CELL_PAD
    coords = torch.floor((x - x.min(dim=0).values) / cell).to(torch.long) + 1  # >= 1: the -1 neighbour stays >= 0
    extent = (coords.max(dim=0).values + 2).tolist()  # +1 neighbour stays < extent: no wrap between rows
    n_graphs = 1 if batch is None else int(batch[-1]) + 1
    strides, total = [], 1
    for e in reversed(extent):
        strides.append(total)
        total *= e
    strides.reverse()
    if total * n_graphs >= _MAX_KEY:
        raise ValueError(
            f"radius_graph(method='cell'): the cell grid ({' x '.join(map(str, extent))} cells x {n_graphs} graphs) "
            "overflows int64 keys; the radius is tiny relative to the extent of the points: use method='kdtree'"
        )
    stride_t = torch.tensor(strides, dtype=torch.long, device=device)
    key = (coords * stride_t).sum(dim=1)
    if batch is not None:
        key = key + batch * total
    sorted_key, order = torch.sort(key)
    # the 3**D neighbour cells as 3**(D-1) rows along the last dimension: its stride is 1, so the 3 cells of a
    # row are the contiguous key range [k - 1, k + 1] (no wrap thanks to the padding of the coordinates)
    offsets = torch.zeros(1, dtype=torch.long, device=device)
    for s in strides[:-1]:
        offsets = (offsets[:, None] + torch.tensor([-s, 0, s], device=device)[None, :]).reshape(-1)
    nkey = (key[:, None] + offsets[None, :]).reshape(-1)  # [N * 3**(D-1)], receiver-major
    lo = torch.searchsorted(sorted_key, nkey - 1, side="left")
    hi = torch.searchsorted(sorted_key, nkey + 1, side="right")
    counts = hi - lo
    recv, send = _expand_ranges(lo, counts, torch.arange(n, device=device).repeat_interleave(offsets.numel()))
    send = order[send]
    d2 = _sq_dist_torch(x, recv, send)
    keep = d2 < r * r
    return recv[keep], send[keep], d2[keep]


def _expand_ranges(start: torch.Tensor, counts: torch.Tensor, owner: torch.Tensor):
    """For ranges ``[start[k], start[k] + counts[k])`` owned by ``owner[k]``: (owner, index) of every element."""
    total = int(counts.sum())
    rep_owner = torch.repeat_interleave(owner, counts, output_size=total)
    first = torch.cumsum(counts, 0) - counts
    inner = torch.arange(total, device=start.device) - torch.repeat_interleave(first, counts, output_size=total)
    return rep_owner, torch.repeat_interleave(start, counts, output_size=total) + inner


def _brute_pairs(x: torch.Tensor, batch: torch.Tensor | None, r: float):
    r2 = r * r
    recvs, sends, d2s = [], [], []
    for start, stop in _graph_ranges(batch, x.shape[0]):
        xs = x[start:stop]
        m = stop - start
        rows = max(1, _BRUTE_CHUNK // m)
        for a in range(0, m, rows):
            xa = xs[a : a + rows]
            d2 = torch.zeros(xa.shape[0], m, dtype=torch.float64, device=x.device)
            for k in range(x.shape[1]):
                diff = xa[:, None, k] - xs[None, :, k]
                d2 += diff * diff
            i, j = (d2 < r2).nonzero(as_tuple=True)
            recvs.append(i + (start + a))
            sends.append(j + start)
            d2s.append(d2[i, j])
    return torch.cat(recvs), torch.cat(sends), torch.cat(d2s)


# ----------------------------------------------------------------------------------------------------------------
# shared post-processing


def _finalize(recv: torch.Tensor, send: torch.Tensor, d2: torch.Tensor, n: int, loop: bool, cap: int | None):
    if not loop:
        keep = recv != send
        recv, send, d2 = recv[keep], send[keep], d2[keep]
    if cap is not None and recv.numel():
        degree = torch.bincount(recv, minlength=n)
        max_degree = int(degree.max())
        if max_degree > cap:
            warnings.warn(
                f"radius_graph: a receiver has {max_degree} neighbours{' (self loop included)' if loop else ''}, "
                f"more than max_num_neighbors={cap}; keeping the nearest {cap} per receiver "
                f"({int((degree > cap).sum())} of {n} receivers truncated)",
                UserWarning,
                stacklevel=3,
            )
            # order by (receiver, d2, sender) with three stable sorts, then rank within each receiver
            perm = torch.argsort(send, stable=True)
            perm = perm[torch.argsort(d2[perm], stable=True)]
            perm = perm[torch.argsort(recv[perm], stable=True)]
            recv, send = recv[perm], send[perm]
            first = torch.cumsum(degree, 0) - degree
            rank = torch.arange(recv.numel(), device=recv.device) - first[recv]
            keep = rank < cap
            recv, send = recv[keep], send[keep]
    key = recv * n + send
    if key.device.type == "cpu":  # numpy's sort and integer division are ~2x faster than torch's on the host
        key_np = np.sort(key.numpy())
        recv_np = key_np // n
        return torch.from_numpy(np.stack([key_np - recv_np * n, recv_np]))
    key, _ = torch.sort(key)
    recv = torch.div(key, n, rounding_mode="floor")
    return torch.stack([key - recv * n, recv])
