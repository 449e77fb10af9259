"""The package's layers: a module imports only from its own layer or the layers below it, and the
module graph (imports inside functions included) has no cycles."""
import ast
from pathlib import Path

import pytest

from spine_model import PACKAGE

LAYERS = ["core", "laws", "model", "mbs", "loading", "cases", "calibration", "validation", "studies", "report"]
"""Lowest first. 'core' are the package's top-level modules (constants, atomic file writing, logging)."""


def module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(["spine_model"] + parts)


def layer_of(module: str) -> str:
    parts = module.split(".")
    if len(parts) >= 2 and parts[1] in LAYERS:
        return parts[1]
    return "core"


def imports_of(path: Path, known: set[str]) -> set[str]:
    """The spine_model modules ``path`` imports (anywhere in the file); 'from spine_model.x import y'
    counts as importing spine_model.x.y when that is a module, else spine_model.x."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.startswith("spine_model")}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and (node.module or "").startswith("spine_model"):
            for alias in node.names:
                sub = f"{node.module}.{alias.name}"
                found.add(sub if sub in known else node.module)
    return {m for m in found if m in known}


@pytest.fixture(scope="module")
def graph():
    files = {module_name(p): p for p in PACKAGE.rglob("*.py")}
    known = set(files)
    return {m: imports_of(p, known) - {m} for m, p in files.items()}


def test_every_subpackage_is_a_known_layer():
    packages = {p.name for p in PACKAGE.iterdir() if p.is_dir() and (p / "__init__.py").is_file()}
    assert packages <= set(LAYERS), f"subpackages without a layer in LAYERS: {sorted(packages - set(LAYERS))}"
    assert set(LAYERS) - {"core"} <= packages


def test_no_module_imports_from_a_layer_above(graph):
    upward = [f"{m} ({layer_of(m)}) imports {i} ({layer_of(i)})" for m, imported in sorted(graph.items())
              for i in sorted(imported) if LAYERS.index(layer_of(i)) > LAYERS.index(layer_of(m))]
    assert not upward, "imports from a higher layer:\n" + "\n".join(upward)


def test_module_graph_has_no_cycles(graph):
    # a package's __init__ importing nothing keeps 'spine_model.x' -> 'spine_model.x.y' edges out
    state, cycles = {}, []

    def visit(module, stack):
        state[module] = "open"
        for target in sorted(graph.get(module, ())):
            if state.get(target) == "open":
                cycles.append(" -> ".join(stack[stack.index(target):] + [target]))
            elif target not in state:
                visit(target, stack + [target])
        state[module] = "done"

    for module in sorted(graph):
        if module not in state:
            visit(module, [module])
    assert not cycles, "import cycles:\n" + "\n".join(cycles)


def test_the_layer_check_sees_an_upward_import(tmp_path):
    """The check itself: a laws module importing the mbs layer is reported."""
    bad = tmp_path / "bad.py"
    bad.write_text("def f():\n    from spine_model.mbs import builder\n")
    assert imports_of(bad, {"spine_model.mbs.builder", "spine_model.mbs"}) == {"spine_model.mbs.builder"}
    assert LAYERS.index(layer_of("spine_model.mbs.builder")) > LAYERS.index(layer_of("spine_model.laws.tissue"))
