"""Deprecated aliases for names and modules that moved (kept for one release).

Two kinds of alias, each warning with :class:`DeprecationWarning` on use:

* :func:`moved_module` registers an old dotted module name in
  :data:`sys.modules` as a proxy that imports the new module on first attribute
  access, so ``from old.path import name`` keeps working. The proxy is a
  module object, so it can stand in for a module whose package attribute of
  the same name is now a function (``mechmanip.lcp.lemke``).
* :func:`module_getattr` builds a PEP 562 ``__getattr__`` for a module whose
  public names moved elsewhere.

Every alias is listed in :data:`MOVED_MODULES` or in the module's own table,
so the import-direction test can check that aliases point at real modules and
that nothing else imports against the direction.

Examples
--------
>>> import warnings
>>> from mechmanip._deprecation import MOVED_MODULES
>>> MOVED_MODULES["mechmanip.scene"]
'mechmanip.app.scene'
"""

from __future__ import annotations

import importlib
import sys
import types
import warnings
from collections.abc import Callable, Mapping
from typing import Any

__all__ = ["MOVED_MODULES", "install_moved_modules", "module_getattr", "moved_module"]

#: Old module name -> new module name. Removed in the release after 0.2.
MOVED_MODULES: dict[str, str] = {
    "mechmanip.cli": "mechmanip.app.cli",
    "mechmanip.scene": "mechmanip.app.scene",
    "mechmanip.tour": "mechmanip.app.tour",
    "mechmanip.convex.equilibrium": "mechmanip.convex.static_equilibrium",
    "mechmanip.lcp.lemke": "mechmanip.lcp.complementarity",
    "mechmanip.convex.push_planning": "mechmanip.planning.push_planning",
}


class _MovedModule(types.ModuleType):
    """A stand-in for a moved module: imports the new one lazily and warns."""

    def __init__(self, old: str, new: str) -> None:
        super().__init__(old, f"Deprecated alias of :mod:`{new}`.")
        self.__dict__["_mechmanip_new_name"] = new

    def __getattr__(self, name: str) -> Any:
        if name.startswith("__") and name.endswith("__"):
            raise AttributeError(name)
        new = self.__dict__["_mechmanip_new_name"]
        warnings.warn(
            f"module {self.__name__} moved to {new}; import {new} instead "
            "(the old name goes in the next release)",
            DeprecationWarning,
            stacklevel=2,
        )
        return getattr(importlib.import_module(new), name)

    def __dir__(self) -> list[str]:
        return dir(importlib.import_module(self.__dict__["_mechmanip_new_name"]))


def moved_module(old: str, new: str) -> types.ModuleType:
    """Register ``old`` in :data:`sys.modules` as a deprecated alias of module ``new``.

    Parameters
    ----------
    old, new : str
        Dotted module names.

    Returns
    -------
    types.ModuleType
        The proxy registered under ``old`` (an existing real module is kept).

    Examples
    --------
    >>> import sys
    >>> proxy = moved_module("mechmanip._doc_old", "mechmanip.tolerances")
    >>> sys.modules["mechmanip._doc_old"] is proxy
    True
    >>> del sys.modules["mechmanip._doc_old"]
    """
    if not isinstance(old, str) or not isinstance(new, str):
        raise TypeError(f"module names must be strings, got {old!r} and {new!r}")
    existing = sys.modules.get(old)
    if existing is not None:
        return existing
    proxy = _MovedModule(old, new)
    sys.modules[old] = proxy
    return proxy


def install_moved_modules(prefix: str) -> None:
    """Register every alias of :data:`MOVED_MODULES` whose old name is directly in ``prefix``.

    Examples
    --------
    >>> install_moved_modules("mechmanip")
    >>> import sys
    >>> "mechmanip.scene" in sys.modules
    True
    """
    depth = prefix.count(".") + 1
    for old, new in MOVED_MODULES.items():
        if old.startswith(prefix + ".") and old.count(".") == depth:
            moved_module(old, new)


def module_getattr(module_name: str, moved: Mapping[str, tuple[str, str]]) -> Callable[[str], Any]:
    """A PEP 562 ``__getattr__`` resolving deprecated names of a module.

    Parameters
    ----------
    module_name : str
        The module that used to hold the names (for the message).
    moved : mapping
        Old name -> (new module, new name).

    Examples
    --------
    >>> import warnings
    >>> get = module_getattr("mechmanip.old", {"UNIT": ("mechmanip.tolerances", "UNIT_ATOL")})
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     value = get("UNIT")
    >>> value, caught[0].category.__name__
    (1e-09, 'DeprecationWarning')
    """

    def __getattr__(name: str) -> Any:
        if name not in moved:
            raise AttributeError(f"module {module_name!r} has no attribute {name!r}")
        new_module, new_name = moved[name]
        warnings.warn(
            f"{module_name}.{name} is deprecated; use {new_module}.{new_name} "
            "(the old name goes in the next release)",
            DeprecationWarning,
            stacklevel=2,
        )
        return getattr(importlib.import_module(new_module), new_name)

    # the table stays readable, so that a test can check every alias resolves
    __getattr__.moved = dict(moved)  # type: ignore[attr-defined]
    return __getattr__
