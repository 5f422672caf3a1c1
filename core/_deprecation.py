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
from typing import Any, TypeVar

from mechmanip.errors import ValidationError

_T = TypeVar("_T")

__all__ = [
    "MOVED_MODULES",
    "install_moved_modules",
    "module_getattr",
    "moved_module",
    "renamed_keyword",
    "renamed_keywords",
    "warn_deprecated",
]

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


def warn_deprecated(old: str, new: str, *, stacklevel: int = 3) -> None:
    """Warn, in the package's one wording, that ``old`` is deprecated in favour of ``new``.

    ``stacklevel=3`` points at the caller of the function that calls this one
    (a deprecated property or keyword).

    Examples
    --------
    >>> import warnings
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     warn_deprecated("Result.solved", "Result.holds")
    >>> str(caught[0].message)
    'Result.solved is deprecated; use Result.holds (the old name goes in the next release)'
    """
    warnings.warn(
        f"{old} is deprecated; use {new} (the old name goes in the next release)",
        DeprecationWarning,
        stacklevel=stacklevel,
    )


def renamed_keyword(
    function: str, old: tuple[str, _T | None], new: tuple[str, _T | None], default: _T
) -> _T:
    """The value of a renamed keyword: the new one, else the old one (warning), else the default.

    Parameters
    ----------
    function : str
        Name of the function (for the messages).
    old, new : (str, value or None)
        The deprecated and the new keyword with the values passed (None: not passed).
    default : object
        The default of the new keyword.

    Raises
    ------
    ValidationError
        Both spellings were passed.

    Examples
    --------
    >>> renamed_keyword("f", ("tol", None), ("atol", 0.5), 1.0)
    0.5
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     value = renamed_keyword("f", ("tol", 0.25), ("atol", None), 1.0)
    >>> value, caught[0].category.__name__
    (0.25, 'DeprecationWarning')
    """
    (old_name, old_value), (new_name, new_value) = old, new
    if old_value is None:
        return default if new_value is None else new_value
    if new_value is not None:
        raise ValidationError(f"{function}: pass {new_name} only, not also {old_name}")
    warn_deprecated(f"{function}({old_name}=...)", f"{new_name}=", stacklevel=4)
    return old_value


def renamed_keywords(
    function: str, given: Mapping[str, Any], renamed: Mapping[str, str]
) -> dict[str, Any]:
    """Map old keyword spellings (``**deprecated`` of a function) to new ones, warning for each.

    Raises
    ------
    TypeError
        For a keyword that is neither current nor a known old spelling (as Python would).

    Examples
    --------
    >>> with warnings.catch_warnings(record=True):
    ...     warnings.simplefilter("always")
    ...     renamed_keywords("lemke", {"max_iter": 10}, {"max_iter": "max_iterations"})
    {'max_iterations': 10}
    """
    out: dict[str, Any] = {}
    for old, value in given.items():
        if old not in renamed:
            raise TypeError(f"{function}() got an unexpected keyword argument {old!r}")
        warn_deprecated(f"{function}(..., {old}=)", f"{renamed[old]}=", stacklevel=4)
        out[renamed[old]] = value
    return out
