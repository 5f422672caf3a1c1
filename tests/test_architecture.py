"""The shape of the code: layers, cycles, private names, module sizes, bare thresholds.

Walks the abstract syntax tree of every module of the installed package (lazy
imports inside functions and ``TYPE_CHECKING`` blocks included) and checks:

* imports flow one way: model (``mechmanip``) -> engines (``symbolic`` ->
  ``convex`` -> ``lcp`` -> ``planning``) -> application (``mechmanip.app``);
  a layer imports only layers below it (STYLE.md habit 1);
* no import cycle between modules;
* no module imports another module's private (underscore) names;
* no module is longer than 800 lines;
* no bare small float literal (a threshold) appears outside ``tolerances.py``;
* no two public functions of different engines share a name unless they are
  the same function.

Deprecated aliases of moved modules are data (``mechmanip._deprecation``), not
imports; the test checks that each points at a real module.
"""

from __future__ import annotations

import ast
import importlib
import inspect
import tomllib
from collections.abc import Iterator
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE_DIRS: dict[str, str] = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"][
    "setuptools"
]["package-dir"]

#: Layer of each top-level part, lowest first. A module may import its own layer
#: and any layer with a smaller number.
LAYERS: dict[str, int] = {
    "mechmanip": 0,
    "mechmanip.symbolic": 1,
    "mechmanip.convex": 2,
    "mechmanip.lcp": 3,
    "mechmanip.planning": 4,
    "mechmanip.app": 5,
}
MAX_LINES = 800
SMALL_FLOAT = 1e-3


def _modules() -> Iterator[tuple[str, Path]]:
    for package, folder in PACKAGE_DIRS.items():
        base = ROOT / folder
        for path in sorted(base.rglob("*.py")):
            rel = path.relative_to(base).with_suffix("")
            parts = [p for p in rel.parts if p != "__init__"]
            # sub-packages with their own mapping are walked under their own name
            name = ".".join([package, *parts])
            if package == "mechmanip" and parts and f"mechmanip.{parts[0]}" in PACKAGE_DIRS:
                continue
            yield name, path


MODULES: dict[str, Path] = dict(_modules())


def _part(module: str) -> str:
    """The layer part a module belongs to (the longest mapped prefix)."""
    best = "mechmanip"
    for part in LAYERS:
        if (module == part or module.startswith(part + ".")) and len(part) > len(best):
            best = part
    return best


def _resolve(module: str, node: ast.ImportFrom) -> str:
    if node.level == 0:
        return node.module or ""
    is_package = MODULES[module].name == "__init__.py"
    base = module.split(".")
    base = base if is_package else base[:-1]
    base = base[: len(base) - (node.level - 1)]
    return ".".join([*base, node.module] if node.module else base)


def _imports(module: str) -> Iterator[tuple[str, int, list[str]]]:
    """(imported module, line, imported names) for every import in a module, lazy ones too."""
    tree = ast.parse(MODULES[module].read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, node.lineno, []
        elif isinstance(node, ast.ImportFrom):
            target = _resolve(module, node)
            names = [a.name for a in node.names]
            yield target, node.lineno, names
        elif (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Attribute)
            and node.func.attr == "import_module"
            and node.args
            and isinstance(node.args[0], ast.Constant)
            and isinstance(node.args[0].value, str)
        ):
            yield node.args[0].value, node.lineno, []


def _internal_edges() -> dict[str, set[str]]:
    """module -> the package modules it imports (``from pkg import mod`` resolved to mod)."""
    edges: dict[str, set[str]] = {m: set() for m in MODULES}
    for module in MODULES:
        for target, _, names in _imports(module):
            if not target.startswith("mechmanip"):
                continue
            for name in names:
                if f"{target}.{name}" in MODULES:
                    edges[module].add(f"{target}.{name}")
            plain = not names or not all(f"{target}.{n}" in MODULES for n in names)
            if target in MODULES and plain:
                edges[module].add(target)
    return edges


def test_the_walk_sees_every_layer() -> None:
    parts = {_part(m) for m in MODULES}
    assert parts == set(LAYERS)
    assert "mechmanip.app.cli" in MODULES and "mechmanip.lcp.complementarity" in MODULES


def test_imports_flow_downward_only() -> None:
    wrong = []
    for module in MODULES:
        own = LAYERS[_part(module)]
        for target, line, _ in _imports(module):
            if target.startswith("mechmanip") and LAYERS[_part(target)] > own:
                wrong.append(f"{module}:{line} imports {target}")
    assert wrong == []


def test_no_import_cycles() -> None:
    edges = _internal_edges()
    # Tarjan's strongly connected components
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    cycles: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(edges[v]):
            if w == v:
                continue
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                cycles.append(sorted(component))

    for v in sorted(edges):
        if v not in index:
            visit(v)
    # a package __init__ re-exporting its own modules is not a cycle of modules
    real = [
        c
        for c in cycles
        if not all(
            MODULES[m].name == "__init__.py" or any(m.startswith(o + ".") for o in c) for m in c
        )
    ]
    assert real == []


def test_no_module_imports_private_names_of_another() -> None:
    wrong = []
    for module in MODULES:
        for target, line, names in _imports(module):
            if not target.startswith("mechmanip") or target == module:
                continue
            for name in names:
                if name.startswith("_") and not name.startswith("__"):
                    wrong.append(f"{module}:{line} imports {target}.{name}")
    assert wrong == []


@pytest.mark.parametrize("module", sorted(MODULES))
def test_module_is_short_enough_to_hold(module: str) -> None:
    lines = len(MODULES[module].read_text().splitlines())
    assert lines <= MAX_LINES, f"{module} has {lines} lines; split it by book section"


def test_no_bare_thresholds_outside_tolerances() -> None:
    wrong = []
    for module, path in MODULES.items():
        if module == "mechmanip.tolerances":
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if (
                isinstance(node, ast.Constant)
                and isinstance(node.value, float)
                and 0.0 < abs(node.value) < SMALL_FLOAT
            ):
                wrong.append(f"{module}:{node.lineno}: {node.value!r}")
    assert wrong == [], "name these thresholds in mechmanip.tolerances"


def test_public_functions_share_a_name_across_engines_only_when_identical() -> None:
    owners: dict[str, dict[str, object]] = {}
    for module in MODULES:
        if module.endswith("__init__") or "._" in module:
            continue
        mod = importlib.import_module(module)
        for name in getattr(mod, "__all__", ()):
            obj = getattr(mod, name)
            if not (inspect.isfunction(obj) or inspect.isclass(obj)):
                continue
            owners.setdefault(name, {})[_part(module)] = obj
    clashes = [
        f"{name}: {sorted(parts)}"
        for name, parts in owners.items()
        if len({id(o) for o in parts.values()}) > 1
        and len({p for p in parts if p != "mechmanip.app"}) > 1
    ]
    assert clashes == []


def test_deprecated_module_aliases_point_at_real_modules() -> None:
    from mechmanip._deprecation import MOVED_MODULES

    for old, new in MOVED_MODULES.items():
        assert new in MODULES, new
        assert old not in MODULES, f"{old} still exists as a file"
