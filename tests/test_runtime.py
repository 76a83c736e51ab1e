"""The allocator setting (``matgns.runtime``): what it asks glibc, what it leaves alone, and its physical effect
(a freed big tensor is reused without new page faults)."""

from __future__ import annotations

import ast
import platform
import resource
import subprocess
import sys
from pathlib import Path

import pytest

from matgns import runtime


class FakeGlibc:
    """Records ``mallopt`` calls instead of changing this test process's allocator."""

    def __init__(self, accept: bool = True):
        self.calls: list[tuple[int, int]] = []
        self.accept = accept

    def mallopt(self, param: int, value: int) -> int:
        self.calls.append((param, value))
        return int(self.accept)


@pytest.fixture
def fake(monkeypatch):
    libc = FakeGlibc()
    monkeypatch.setattr(runtime, "_glibc", lambda: libc)
    return libc


def test_retain_serves_big_blocks_from_the_heap_and_never_trims_it(fake):
    said = runtime.configure_allocator("retain", environ={})
    assert fake.calls == [(runtime.M_MMAP_MAX, 0), (runtime.M_TRIM_THRESHOLD, 2**31 - 1)]
    assert "retain" in said and "M_MMAP_MAX=0" in said


def test_system_leaves_glibc_alone(fake):
    assert "system" in runtime.configure_allocator("system", environ={})
    assert fake.calls == []


@pytest.mark.parametrize("env", [{"MALLOC_MMAP_MAX_": "65536"}, {"GLIBC_TUNABLES": "glibc.malloc.mmap_max=0"},
                                 {"LD_PRELOAD": "/usr/lib/x86_64-linux-gnu/libjemalloc.so.2"}])  # fmt: skip
def test_an_allocator_configured_in_the_environment_is_kept(fake, env):
    said = runtime.configure_allocator("retain", environ=env)
    assert fake.calls == [] and "left as configured" in said and next(iter(env.values())) in said


def test_not_glibc_or_refused_is_reported_not_hidden(monkeypatch):
    monkeypatch.setattr(runtime, "_glibc", lambda: None)
    assert "not glibc" in runtime.configure_allocator("retain", environ={})
    monkeypatch.setattr(runtime, "_glibc", lambda: FakeGlibc(accept=False))
    assert "refused" in runtime.configure_allocator("retain", environ={})


def test_a_bad_mode_names_the_value_and_the_allowed_ones():
    with pytest.raises(ValueError, match=r"runtime.allocator='jemalloc'; allowed: retain, system"):
        runtime.configure_allocator("jemalloc", environ={})


PAGE_FAULTS = """
import resource, sys, torch
from matgns.runtime import configure_allocator
print(configure_allocator(sys.argv[1], environ={}), file=sys.stderr)
faults = []
for _ in range(8):  # a "step": six 71 MB tensors alive together, then freed (activations, then backward)
    before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
    tensors = [torch.empty(138_000, 128).fill_(1.0) for _ in range(6)]
    del tensors
    faults.append(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before)
print(faults)
"""
TENSOR_BYTES = 138_000 * 128 * 4  # one 71 MB float32 tensor of PAGE_FAULTS


def fault_unit() -> int:
    """Bytes one minor page fault brings in for a fresh anonymous mapping: the page size, or 2 MiB where
    transparent huge pages are on for every mapping (``[always]``)."""
    thp = Path("/sys/kernel/mm/transparent_hugepage/enabled")
    if thp.is_file() and "[always]" in thp.read_text():
        return 2 * 2**20
    return resource.getpagesize()


@pytest.mark.skipif(runtime._glibc() is None, reason="the allocator setting applies to glibc only")
def test_retain_reuses_freed_big_tensors_without_page_faults():
    """A 71 MB tensor is 17,250 pages of 4 KiB (the page size and transparent huge pages read from this machine).
    glibc's default maps and unmaps every such block, so each step faults all its pages in again; retained, once
    the heap has grown to the step's size (2-4 steps), a step reuses the freed blocks (under 1 % of them)."""
    faults = {mode: ast.literal_eval(subprocess.run([sys.executable, "-c", PAGE_FAULTS, mode], capture_output=True,
                                                    text=True, check=True).stdout.strip().splitlines()[-1])
              for mode in ("system", "retain")}  # fmt: skip
    pages = 6 * TENSOR_BYTES // fault_unit()
    assert all(n >= 0.95 * pages for n in faults["system"]), (faults, pages)
    # The heap settles after a few steps (measured: 2 here when idle, 4 under load); the last step reuses it.
    assert faults["retain"][-1] < 0.01 * pages + 100, (faults, pages)


SAME_STEPS = """
import hashlib, sys, torch
from matgns.runtime import configure_allocator
configure_allocator(sys.argv[1], environ={})
from matgns.models.gns import GNS, GNSConfig, noisy_training_pair
torch.manual_seed(0)
torch.set_num_threads(1)
meta = {"dim": 2, "bounds": [[0.0, 1.0], [0.0, 1.0]], "vel_mean": [0.0, 0.0], "vel_std": [1e-3, 1e-3],
        "acc_mean": [0.0, 0.0], "acc_std": [1e-4, 1e-4]}
model = GNS(GNSConfig(latent_dim=16, hidden_dim=16, num_message_passing=2, connectivity_radius=0.05), meta)
n = 3000  # ~37 neighbours each: edge tensors of ~110K x 16 floats (7 MB), far above glibc's 128 KiB mmap threshold
seq = torch.rand(n, 1, 2) * 0.8 + 0.1 + torch.arange(6.0)[None, :, None] * 1e-3
types = torch.full((n,), 5)
batch = torch.zeros(n, dtype=torch.long)
edges = model.build_graph(seq[:, -1], batch).shape[1]
optimizer = torch.optim.Adam(model.parameters(), lr=1e-3, fused=True)
for _ in range(3):
    noisy, acc = noisy_training_pair(model, seq, seq[:, -1] + 1e-3, types)
    loss = ((model(noisy, types, batch) - acc) ** 2).mean()
    optimizer.zero_grad()
    loss.backward()
    optimizer.step()
digest = hashlib.sha256(b"".join(p.detach().numpy().tobytes() for p in model.parameters())).hexdigest()
print(f"{loss.item()!r} {digest} {edges}")
"""


def test_the_allocator_changes_no_result():
    """Three training steps from the same seed end in the same loss and bit-identical weights either way."""
    outputs = {mode: subprocess.run([sys.executable, "-c", SAME_STEPS, mode], capture_output=True, text=True,
                                    check=True).stdout.strip().splitlines()[-1]
               for mode in ("system", "retain")}  # fmt: skip
    assert outputs["system"] == outputs["retain"], outputs
    edges = outputs["system"].split()[-1]
    # The step's edge tensors (latent 16, float32) are above the default mmap threshold, 128 KiB, so the retained
    # heap really serves blocks that glibc's default would map and unmap.
    assert edges != "None" and int(edges) * 16 * 4 > 128 * 1024, outputs


def test_cpu_name_reads_the_model_name_and_falls_back_to_platform(tmp_path):
    info = tmp_path / "cpuinfo"
    info.write_text("processor\t: 0\nvendor_id\t: AuthenticAMD\nmodel name\t: AMD EPYC 7B13\nflags\t: avx2\n")
    assert runtime.cpu_name(info) == "AMD EPYC 7B13"
    fallback = runtime.cpu_name(tmp_path / "missing")
    assert fallback and fallback == (platform.processor() or platform.machine() or "unknown CPU")
