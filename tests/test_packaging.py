"""The distribution's layout: sub-package folders listed, names mapped, tools configured."""

from __future__ import annotations

import importlib
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
SETUPTOOLS = PYPROJECT["tool"]["setuptools"]


def _folder_packages() -> set[str]:
    """Package names implied by the folders on disk (folders holding an __init__.py)."""
    names: set[str] = set()
    for package, folder in SETUPTOOLS["package-dir"].items():
        base = ROOT / folder
        for init in base.rglob("__init__.py"):
            rel = init.parent.relative_to(base)
            parts = [package, *rel.parts] if rel.parts else [package]
            names.add(".".join(parts))
    return names


def test_every_subpackage_folder_is_listed_in_packages() -> None:
    listed = set(SETUPTOOLS["packages"])
    on_disk = _folder_packages()
    missing = on_disk - listed
    assert missing == set(), f"folders missing from [tool.setuptools] packages: {missing}"
    assert listed - on_disk == set(), f"packages listed without a folder: {listed - on_disk}"


def test_engine_folders_map_to_subpackages() -> None:
    assert SETUPTOOLS["package-dir"] == {
        "mechmanip": "core",
        "mechmanip.symbolic": "symbolic",
        "mechmanip.convex": "convex",
        "mechmanip.lcp": "lcp",
        "mechmanip.planning": "planning",
        "mechmanip.app": "app",
    }


@pytest.mark.parametrize("name", sorted(set(SETUPTOOLS["packages"])))
def test_listed_packages_import_by_full_name(name: str) -> None:
    module = importlib.import_module(name)
    assert module.__name__ == name


def test_console_script_and_typing_marker() -> None:
    assert PYPROJECT["project"]["scripts"]["mechmanip"] == "mechmanip.app.cli:main"
    assert (ROOT / "core" / "py.typed").exists()


def test_runtime_dependencies_exclude_test_tools() -> None:
    runtime = " ".join(PYPROJECT["project"]["dependencies"])
    for tool in ("pytest", "hypothesis", "nbmake", "ruff", "mypy"):
        assert tool not in runtime
    for dep in ("numpy", "scipy", "sympy", "cvxpy", "clarabel", "casadi", "matplotlib"):
        assert dep in runtime


def test_bare_engine_imports_are_banned_in_ruff() -> None:
    banned = PYPROJECT["tool"]["ruff"]["lint"]["flake8-tidy-imports"]["banned-api"]
    assert {"convex", "lcp", "symbolic", "core", "planning", "app"} <= set(banned)
    assert "TID" in PYPROJECT["tool"]["ruff"]["lint"]["select"]


def test_mypy_is_strict_on_the_package() -> None:
    mypy = PYPROJECT["tool"]["mypy"]
    assert mypy["strict"] is True
    assert mypy["packages"] == ["mechmanip"]


def test_engine_modules_are_not_shadowed_by_re_exports() -> None:
    """A package attribute named like a sub-module must still be that module."""
    import pkgutil
    import types

    for package in (
        "mechmanip",
        "mechmanip.convex",
        "mechmanip.lcp",
        "mechmanip.symbolic",
        "mechmanip.planning",
        "mechmanip.app",
    ):
        pkg = importlib.import_module(package)
        for info in pkgutil.iter_modules(pkg.__path__):
            importlib.import_module(f"{package}.{info.name}")
            attr = getattr(pkg, info.name, None)
            assert attr is None or isinstance(attr, types.ModuleType), f"{package}.{info.name}"
