"""The layer contract: every import inside ``src/matgns`` (module level and inside functions) goes down the layers

    tasks -> workflows -> lit -> models / data / mpm / graph / viz / rollout / metrics / physics / objectives
          / stats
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
              "matgns.metrics", "matgns.physics", "matgns.objectives", "matgns.stats"]),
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


DYNAMIC = {"import_module", "__import__"}  # importlib.import_module("matgns.x"), __import__("matgns.x")


def _imported_names(name: str, is_package: bool, source: str) -> list[str]:
    """Every module name ``source`` imports: absolute and relative imports (resolved against ``name``), at module
    level or inside functions, and dynamic imports of a string literal."""
    package = name if is_package else name.rsplit(".", 1)[0]
    out = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            out += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")
                anchor = anchor[: len(anchor) - (node.level - 1)]
                base = ".".join([*anchor, base] if base else anchor)
            out += [f"{base}.{a.name}" for a in node.names] + [base]
        elif isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant):
            func = node.func
            called = func.attr if isinstance(func, ast.Attribute) else func.id if isinstance(func, ast.Name) else ""
            if called in DYNAMIC and isinstance(node.args[0].value, str):
                out.append(node.args[0].value)
    return out


def imports_of(name: str, source: str, known: dict[str, Path], is_package: bool = False) -> set[str]:
    """The matgns modules ``source`` (module ``name``) imports (a name imported from a package counts as that
    package's submodule when there is one)."""
    found = set()
    for target in _imported_names(name, is_package, source):
        while target not in known and "." in target:
            target = target.rsplit(".", 1)[0]
        if target in known and target != name and target.startswith("matgns"):
            found.add(target)
    return found


def imports() -> dict[str, set[str]]:
    """module -> the matgns modules it imports anywhere in its body."""
    known = modules()
    graph: dict[str, set[str]] = defaultdict(set)
    for name, path in known.items():
        graph[name] |= imports_of(name, path.read_text(), known, path.name == "__init__.py")
    return graph


def upward(graph: dict[str, set[str]]) -> list[str]:
    return [f"{a} ({LAYERS[layer(a)][0]}) imports {b} ({LAYERS[layer(b)][0]})"
            for a, targets in graph.items() for b in sorted(targets)
            if layer(b) < layer(a) and not (b == "matgns" or a.startswith(b + "."))]  # fmt: skip


def test_every_module_sits_in_a_layer_and_the_flat_package_is_small():
    assert all(layer(m) is not None for m in modules())
    flat = sorted(p.stem for p in SRC.glob("*.py") if p.stem != "__init__")
    assert flat == ["atomic", "diskcheck", "metrics", "objectives", "physics", "rollout", "runtime", "stats",
                    "validation"]


def test_imports_only_go_down_the_layers():
    found = upward(imports())
    assert not found, "\n".join(found)


@pytest.mark.parametrize("added", [
    "from ..tasks import builders",                      # relative
    "from matgns.tasks import builders",                 # absolute
    "import importlib\nimportlib.import_module('matgns.tasks.builders')",  # dynamic
    "def later():\n    from matgns.workflows.training import fit_stage",   # inside a function
])  # fmt: skip
def test_the_contract_catches_an_upward_import_of_every_kind(added):
    """Mutation: lit/module.py with one upward import added fails the contract."""
    known = modules()
    source = known["matgns.lit.module"].read_text() + "\n" + added + "\n"
    found = upward({"matgns.lit.module": imports_of("matgns.lit.module", source, known)})
    assert found and all("imports matgns.tasks" in f or "imports matgns.workflows" in f for f in found)


ROOT = SRC.parents[1]
ENTRY_SCRIPTS = ["generate.py", "train.py", "evaluate.py", "analyze.py", "invert.py"]


@pytest.mark.parametrize("script", ENTRY_SCRIPTS)
def test_entry_scripts_are_thin_and_call_only_the_tasks(script):
    """An entry script composes the config and calls one task: it imports matgns.tasks only."""
    known = modules()
    found = imports_of("entry", (ROOT / script).read_text(), known)
    assert found and all(m.startswith("matgns.tasks") for m in found), found


def test_benchmarks_sit_on_top_and_nothing_imports_them():
    """The benchmark scripts may use any layer; no module of the package (nor an entry script) imports them."""
    for path in [*SRC.rglob("*.py"), *(ROOT / s for s in ENTRY_SCRIPTS)]:
        names = _imported_names("matgns.x", False, path.read_text())
        assert not [n for n in names if n.split(".")[0] == "benchmarks"], path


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
