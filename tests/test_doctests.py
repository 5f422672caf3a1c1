"""Run every module's doctests by package name, and require an example on every public item.

Doctests are imported through ``mechmanip.*`` names (never by file path: by path
the folders would import under their bare, colliding names).
"""

from __future__ import annotations

import doctest
import importlib
import inspect
import pkgutil

import pytest

import mechmanip

MODULES = sorted(
    info.name
    for info in pkgutil.walk_packages(mechmanip.__path__, prefix="mechmanip.")
    if not info.name.endswith("__main__")
)


@pytest.mark.parametrize("name", MODULES)
def test_module_doctests(name: str) -> None:
    module = importlib.import_module(name)
    result = doctest.testmod(
        module, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE, verbose=False
    )
    assert result.failed == 0, f"{result.failed} doctest(s) failed in {name}"


@pytest.mark.parametrize("name", MODULES)
def test_public_functions_have_running_examples(name: str) -> None:
    module = importlib.import_module(name)
    missing = []
    for attr in getattr(module, "__all__", []):
        obj = getattr(module, attr)
        if not (inspect.isfunction(obj) or inspect.isclass(obj)):
            continue
        if getattr(obj, "__module__", None) != name:
            continue  # re-exported; checked where it is defined
        doc = inspect.getdoc(obj) or ""
        if inspect.isclass(obj) and (issubclass(obj, BaseException) or _is_enum(obj)):
            if not doc:
                missing.append(attr)
            continue
        if ">>>" not in doc:
            missing.append(attr)
    assert not missing, f"public items without a doctest example in {name}: {missing}"


def _is_enum(cls: type) -> bool:
    import enum

    return issubclass(cls, enum.Enum)
