"""The layer contract: every import inside ``src/matgns`` (module level and inside functions) goes down the layers

    tasks -> workflows -> lit -> models / data / mpm / graph / viz / rollout / metrics / physics / objectives
          -> small utilities (atomic, diskcheck, runtime, validation)

and no module imports another one that imports it back (no cycle, even through function-level imports), so the
loop of cli / config_checks / training / preflight / generation / analyses / inverse cannot come back."""

from __future__ import annotations

import ast
import importlib
from collections import defaultdict
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "matgns"
# top to bottom; a module may import its own layer's modules and any lower layer's, never a higher one
LAYERS = [
    ("tasks", ["matgns.tasks"]),
    ("workflows", ["matgns.workflows"]),
    ("lit", ["matgns.lit"]),
    ("core", ["matgns.models", "matgns.data", "matgns.mpm", "matgns.graph", "matgns.viz", "matgns.rollout",
              "matgns.metrics", "matgns.physics", "matgns.objectives"]),
    ("utilities", ["matgns.atomic", "matgns.diskcheck", "matgns.runtime", "matgns.validation", "matgns"]),
]  # fmt: skip


def modules() -> dict[str, Path]:
    out = {}
    for path in SRC.rglob("*.py"):
        parts = ("matgns", *path.relative_to(SRC).with_suffix("").parts)
        out[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    return out


def layer(module: str) -> int:
    best = max((prefix for _, prefixes in LAYERS for prefix in prefixes
                if module == prefix or module.startswith(prefix + ".")), key=len)  # fmt: skip
    return next(i for i, (_, prefixes) in enumerate(LAYERS) if best in prefixes)


def imports() -> dict[str, set[str]]:
    """module -> the matgns modules it imports anywhere in its body (a name imported from a package counts as
    that package's submodule when there is one)."""
    known = modules()
    graph: dict[str, set[str]] = defaultdict(set)
    for name, path in known.items():
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                targets = [f"{node.module}.{a.name}" if f"{node.module}.{a.name}" in known else node.module
                           for a in node.names]  # fmt: skip
            else:
                continue
            for target in targets:
                while target not in known and "." in target:
                    target = target.rsplit(".", 1)[0]
                if target in known and target != name and target.startswith("matgns"):
                    graph[name].add(target)
    return graph


def test_every_module_sits_in_a_layer_and_the_flat_package_is_small():
    assert all(layer(m) is not None for m in modules())
    flat = sorted(p.stem for p in SRC.glob("*.py") if p.stem != "__init__")
    assert flat == ["atomic", "diskcheck", "metrics", "objectives", "physics", "rollout", "runtime", "validation"]


def test_imports_only_go_down_the_layers():
    upward = [f"{a} ({LAYERS[layer(a)][0]}) imports {b} ({LAYERS[layer(b)][0]})"
              for a, targets in imports().items() for b in sorted(targets)
              if layer(b) < layer(a) and not (b == "matgns" or a.startswith(b + "."))]  # fmt: skip
    assert not upward, "\n".join(upward)


def test_no_import_cycle():
    """Between modules, a package's ``__init__`` re-exporting its own submodules excepted."""
    graph = {a: {b for b in targets if not a.startswith(b + ".")} for a, targets in imports().items()}
    cycles, state = [], {}

    def visit(node, stack):
        state[node] = "open"
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == "open":
                cycles.append(" -> ".join([*stack[stack.index(nxt):], nxt]))
            elif nxt not in state:
                visit(nxt, [*stack, nxt])
        state[node] = "done"

    for start in sorted(graph):
        if start not in state:
            visit(start, [start])
    assert not cycles, "\n".join(cycles)


@pytest.mark.parametrize("module", sorted(m for m in modules() if m.startswith(("matgns.tasks", "matgns.workflows",
                                                                                  "matgns.lit"))))  # fmt: skip
def test_each_module_imports_on_its_own(module):
    importlib.import_module(module)


def test_the_package_docstring_names_the_layers():
    import matgns

    for name in ("tasks", "workflows", "lit", "models", "data", "mpm", "graph", "viz"):
        assert f"``{name}``" in matgns.__doc__, name


# The Hydra sweeper's own logic parses Hydra's override grammar; it is the one module below tasks that may.
READS_HYDRA_GRAMMAR = {"matgns.workflows.sweeps"}


def test_only_the_tasks_read_a_hydra_config():
    """Below ``tasks`` nothing imports omegaconf or hydra: workflows take objects and plain values (the tasks
    build them, ``tasks/builders.py``), so they run without a composed config."""
    found = []
    for name, path in modules().items():
        if layer(name) == 0 or name in READS_HYDRA_GRAMMAR:
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            targets = ([a.name for a in node.names] if isinstance(node, ast.Import) else
                       [node.module] if isinstance(node, ast.ImportFrom) and node.module else [])  # fmt: skip
            found += [f"{name} imports {t}" for t in targets if t.split(".")[0] in ("omegaconf", "hydra")]
    assert not found, "\n".join(found)
