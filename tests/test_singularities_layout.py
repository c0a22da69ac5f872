"""The layout of dhkin.singularities: short modules, imports at the top only, no private
names across modules, and layers (each module imports only those below it)."""

from __future__ import annotations

import ast
from pathlib import Path

import dhkin.singularities

PACKAGE = Path(dhkin.singularities.__file__).parent
MODULES = sorted(PACKAGE.glob("*.py"))
#: the layers of dhkin below the package that it may import
BELOW = {"model", "model.dh", "model.snap", "model.cache", "spatial", "tolerances",
         "kinematics", "jacobian", "measures", "robot"}


def imports(path):
    """(level, module, names, inside_function) of every import in one module."""
    tree = ast.parse(path.read_text())
    found = []
    functions = [n for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef,
                                                               ast.AsyncFunctionDef))]
    nested = {id(n) for f in functions for n in ast.walk(f) if n is not f}
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            found.append((node.level, node.module or "", [a.name for a in node.names],
                          id(node) in nested))
        elif isinstance(node, ast.Import):
            found.append((0, node.names[0].name, [], id(node) in nested))
    return found


def test_modules_are_short():
    for path in MODULES:
        assert len(path.read_text().splitlines()) <= 600, path.name


def test_no_imports_inside_functions_and_no_private_names():
    for path in MODULES:
        for level, module, names, inside in imports(path):
            assert not inside, (path.name, module)
            if level:
                assert not [n for n in names if n.startswith("_") and n != "__all__"], (
                    path.name, module, names)


def test_layers():
    """Inside the package the imports form no cycle; outside it only the layers below."""
    graph = {}
    for path in MODULES:
        own = set()
        for level, module, _, _ in imports(path):
            if level == 1:
                own.add(module)
            elif level == 2:
                assert module in BELOW, (path.name, module)
            elif module.startswith("dhkin"):
                raise AssertionError(f"{path.name} imports {module} absolutely")
        graph[path.stem] = own
    done, visiting = set(), set()

    def visit(name):
        assert name not in visiting, f"import cycle through {name}"
        if name in done:
            return
        visiting.add(name)
        for other in graph.get(name, ()):
            visit(other)
        visiting.discard(name)
        done.add(name)

    for name in graph:
        visit(name)
    assert "__init__" not in set().union(*graph.values())
