"""The package's structure, checked: layers, no import cycles, no hidden imports, one home.

Read from the source with ``ast`` (nothing is imported):

* every import of a dhkin module is at module level (none inside functions), so the import
  graph is what the files say;
* no module imports a private name (``_name``) from another module;
* the import graph of dhkin's modules has no cycle, and each module imports only modules of
  its own layer or of the layers below (``LAYERS``, bottom first);
* no module is much over 600 lines.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "dhkin"
MAX_LINES = 650

#: Layers, bottom first: a module may import its own layer and the layers before it.
LAYERS = [
    {"tolerances"},
    {"spatial"},
    {"model"},
    {"_kernels", "kinematics"},
    {"jacobian"},
    {"robot"},
    {"measures", "statics", "trigpoly", "singularities", "zerosets"},
    {"ik"},
    {"redundancy"},
    {"viz"},
    {"book", "tables", "paper", "report"},
    {"cli", "__main__", "__init__"},
]


def modules() -> dict[str, Path]:
    """Dotted names (relative to dhkin) of every module file."""
    found = {}
    for path in sorted(SRC.rglob("*.py")):
        parts = path.relative_to(SRC).with_suffix("").parts
        if parts[-1] == "__init__" and len(parts) > 1:
            parts = parts[:-1]
        found[".".join(parts)] = path
    return found


def top(name: str) -> str:
    return name.split(".")[0]


def layer_of(name: str) -> int:
    for index, members in enumerate(LAYERS):
        if top(name) in members:
            return index
    raise AssertionError(f"dhkin.{name} is in no layer of tests/test_architecture.py")


def imports(name: str, path: Path) -> list[tuple[str, list[str], int, bool]]:
    """``(module, names, line, at_module_level)`` for every import of a dhkin module."""
    tree = ast.parse(path.read_text())
    package = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
    found = []
    module_level = {id(node) for node in tree.body}
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[:len(package) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            elif node.module and node.module.split(".")[0] == "dhkin":
                target = node.module[len("dhkin."):] if node.module != "dhkin" else ""
            else:
                continue
            names = [a.name for a in node.names]
            if not target:  # "from . import x" or "from dhkin import x": modules by name
                for item in names:
                    found.append((item, [], node.lineno, id(node) in module_level))
                continue
            found.append((target, names, node.lineno, id(node) in module_level))
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] == "dhkin":
                    found.append((alias.name[len("dhkin."):], [], node.lineno,
                                  id(node) in module_level))
    return found


MODULES = modules()


@pytest.mark.parametrize("name", sorted(MODULES))
def test_imports_are_at_module_level_and_public(name):
    for target, names, line, at_top in imports(name, MODULES[name]):
        assert at_top, f"dhkin.{name}:{line} imports dhkin.{target} inside a function"
        private = [n for n in names if n.startswith("_") and n != "__version__"]
        assert not private, f"dhkin.{name}:{line} imports private {private} from {target}"


@pytest.mark.parametrize("name", sorted(MODULES))
def test_layers(name):
    own = layer_of(name)
    for target, _, line, _ in imports(name, MODULES[name]):
        if top(target) == top(name) or name == "__init__":
            continue
        assert layer_of(target) <= own, (
            f"dhkin.{name}:{line} imports dhkin.{target}, a layer above it")


def test_no_import_cycles():
    graph = {name: {t for t, _, _, _ in imports(name, path) if t in MODULES or
                    any(m.startswith(t + ".") for m in MODULES)}
             for name, path in MODULES.items()}
    state: dict[str, int] = {}

    def visit(node, trail):
        state[node] = 1
        for nxt in graph.get(node, ()):
            if nxt == node:
                continue
            if state.get(nxt) == 1:
                cycle = trail[trail.index(nxt):] + [nxt] if nxt in trail else [node, nxt]
                raise AssertionError("import cycle: " + " -> ".join(cycle))
            if state.get(nxt) is None:
                visit(nxt, trail + [nxt])
        state[node] = 2

    for name in graph:
        if state.get(name) is None and name != "__init__":
            visit(name, [name])


@pytest.mark.parametrize("name", sorted(MODULES))
def test_module_size(name):
    lines = len(MODULES[name].read_text().splitlines())
    assert lines <= MAX_LINES, f"dhkin.{name} has {lines} lines (more than {MAX_LINES})"
