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


def _reexports() -> dict[str, dict[str, str]]:
    """package ``__init__`` -> {name it re-exports: the module that defines the name}."""
    table: dict[str, dict[str, str]] = {}
    for module, path in MODULES.items():
        if path.name != "__init__.py":
            continue
        names: dict[str, str] = {}
        for node in ast.parse(path.read_text()).body:
            if isinstance(node, ast.ImportFrom):
                target = _resolve(module, node)
                for alias in node.names:
                    if target in MODULES and f"{target}.{alias.name}" not in MODULES:
                        names[alias.asname or alias.name] = target
        table[module] = names
    # a name re-exported through a chain of packages belongs to its defining module
    for names in table.values():
        for name, where in list(names.items()):
            seen = set()
            while where in table and name in table[where] and where not in seen:
                seen.add(where)
                where = table[where][name]
            names[name] = where
    return table


def _internal_edges() -> dict[str, set[str]]:
    """module -> the package modules it imports.

    ``from pkg import mod`` is an edge to ``pkg.mod``; ``from pkg import name``
    where ``pkg/__init__`` re-exports ``name`` is an edge to the module that
    defines ``name`` (importing a re-exported name still runs ``pkg/__init__``,
    which is an edge to it as well, unless the importer lives inside ``pkg``,
    where Python has already run it).
    """
    reexports = _reexports()
    edges: dict[str, set[str]] = {m: set() for m in MODULES}
    for module in MODULES:
        for target, _, names in _imports(module):
            if not target.startswith("mechmanip") or target not in MODULES:
                continue
            inside = module.startswith(target + ".")
            if not names:
                edges[module].add(target)
                continue
            for name in names:
                if f"{target}.{name}" in MODULES:
                    edges[module].add(f"{target}.{name}")
                elif name in reexports.get(target, {}):
                    edges[module].add(reexports[target][name])
                    if not inside:
                        edges[module].add(target)
                else:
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
        for target, line, names in _imports(module):
            if not target.startswith("mechmanip"):
                continue
            # ``from mechmanip import lcp`` imports the sub-package, not the model
            targets = [target] + [f"{target}.{n}" for n in names if f"{target}.{n}" in LAYERS]
            for t in targets:
                if LAYERS[_part(t)] > own:
                    wrong.append(f"{module}:{line} imports {t}")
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
    real = cycles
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


def _constant_value(node: ast.AST) -> object:
    """The value of a float literal or of an arithmetic expression of literals (``10**-9``)."""
    if isinstance(node, ast.Constant):
        return node.value
    if isinstance(node, ast.BinOp | ast.UnaryOp) and all(
        isinstance(n, ast.Constant | ast.BinOp | ast.UnaryOp | ast.operator | ast.unaryop)
        for n in ast.walk(node)
    ):
        try:
            value = eval(compile(ast.Expression(node), "<literal>", "eval"), {"__builtins__": {}})
        except (ArithmeticError, TypeError, ValueError):
            return None
        return (
            float(value) if isinstance(value, int | float) and not isinstance(value, bool) else None
        )
    return None


def test_no_bare_thresholds_outside_tolerances() -> None:
    wrong = []
    for module, path in MODULES.items():
        if module == "mechmanip.tolerances":
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            value = _constant_value(node)
            if isinstance(value, float) and 0.0 < abs(value) < SMALL_FLOAT:
                wrong.append(f"{module}:{node.lineno}: {value!r}")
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


def test_deprecated_name_aliases_point_at_real_names() -> None:
    """Every deprecated alias (a module_getattr table) resolves to a real name.

    These tables are the only references allowed to point upward: they import
    by a string, at the moment an old name is used, and warn.
    """
    seen = 0
    for module in MODULES:
        table = getattr(
            getattr(importlib.import_module(module), "__getattr__", None), "moved", None
        )
        for old, (target, name) in (table or {}).items():
            seen += 1
            assert target in MODULES, f"{module}.{old}: {target} is not a module"
            assert hasattr(importlib.import_module(target), name), f"{module}.{old} -> {name}"
    assert seen > 40  # the walk sees the tables


def test_the_checks_catch_what_they_promise(tmp_path: Path) -> None:
    """The walk itself is tested: an upward import, a package import, a cycle through an
    ``__init__`` and a folded threshold are all seen."""
    global MODULES
    saved = MODULES
    fake = {
        "mechmanip.convex": tmp_path / "convex" / "__init__.py",
        "mechmanip.convex.cyc_x": tmp_path / "convex" / "cyc_x.py",
        "mechmanip.convex.cyc_y": tmp_path / "convex" / "cyc_y.py",
        "mechmanip.geometry": tmp_path / "geometry.py",
    }
    sources = {
        "mechmanip.convex": "from mechmanip.convex.cyc_x import f\n",
        "mechmanip.convex.cyc_x": "from mechmanip.convex.cyc_y import g\ndef f(): pass\n",
        "mechmanip.convex.cyc_y": "def g():\n    from mechmanip.convex import f\n",
        "mechmanip.geometry": "from mechmanip import lcp\nTHRESHOLD = 10**-9\n",
    }
    for name, path in fake.items():
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(sources[name])
    try:
        MODULES = fake
        with pytest.raises(AssertionError, match=r"mechmanip\.lcp"):
            test_imports_flow_downward_only()
        with pytest.raises(AssertionError, match="cyc_x"):
            test_no_import_cycles()
        with pytest.raises(AssertionError, match="1e-09"):
            test_no_bare_thresholds_outside_tolerances()
    finally:
        MODULES = saved
