"""Planar contact modes: Reuleaux-style enumeration, dynamics per mode, force-dual wrench sets.

Mason 2001, sections 8.8-8.10, in four modules, one per topic, whose public
names this module re-exports (``mechmanip.lcp.modes`` keeps working):

* :mod:`mechmanip.lcp.mode_arrangement` (section 8.10, figure 8.8): the mode
  letters and their conventions, :func:`mode_of_twist`, and the arrangement of
  contact normals and tangents on the sphere of unit twists,
  :func:`contact_mode_arrangement`;
* :mod:`mechmanip.lcp.mode_programs` (section 8.8): the linear conditions of
  one mode, Newton-Euler and Coulomb per contact (:func:`mode_program`);
* :mod:`mechmanip.lcp.mode_consistency` (section 8.8): consistency of one mode
  (:func:`solve_mode`) and of all modes (:func:`mode_dynamics`: unique,
  indeterminate or inconsistent), decided by linear programmes through the
  solver seam and re-checked in NumPy;
* :mod:`mechmanip.lcp.mode_cones` (sections 8.9-8.10, figure 8.9): the cone of
  applied wrenches that produce a mode (:func:`mode_wrench_cone`), its force
  duals, and certified membership.

Bodies are the model's :class:`mechmanip.RigidBody` (planar, with contacts in
the world frame); the former ``PlanarBody`` is a deprecated function that
returns one.

Contacts are body points (corners of a polygon, the end of a rod) on fixed
flat surfaces, as in the book's analysis: the contact point's acceleration is
that body point's (eq. 8.114, with the centripetal ``-omega^2 r``); the rolling
of curved bodies, whose contact point moves over the body, is not modelled.

Examples
--------
The old import path keeps every name; a rod end on a floor, pushed up, separates:

>>> from mechmanip.body import RigidBody
>>> from mechmanip.contact import Contact
>>> from mechmanip.lcp import modes
>>> rod = RigidBody(1.0, 1.0, contacts=[Contact([0.0, -1.0], [0.0, 1.0])])
>>> modes.mode_dynamics(rod, [0.0, 1.0, 0.0]).modes, modes.solve_mode is solve_mode
(('s',), True)
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence

from mechmanip._deprecation import module_getattr
from mechmanip.body import RigidBody
from mechmanip.contact import Contact
from mechmanip.lcp.mode_arrangement import (
    MODE_LETTERS,
    ContactModeArrangement,
    ModeCell,
    as_mode_body,
    check_mode,
    contact_mode_arrangement,
    contact_wrench_rows,
    mode_of_twist,
)
from mechmanip.lcp.mode_cones import ModeConeMembership, ModeWrenchCone, mode_wrench_cone
from mechmanip.lcp.mode_consistency import ModeDynamics, ModeSolution, mode_dynamics, solve_mode
from mechmanip.lcp.mode_programs import ModeProgram, ModeState, mode_program, mode_state
from mechmanip.tolerances import MODE_ATOL
from mechmanip.typing import ArrayLike

__all__ = [
    "MODE_ATOL",
    "MODE_LETTERS",
    "ContactModeArrangement",
    "ModeCell",
    "ModeConeMembership",
    "ModeDynamics",
    "ModeProgram",
    "ModeSolution",
    "ModeState",
    "ModeWrenchCone",
    "as_mode_body",
    "check_mode",
    "contact_mode_arrangement",
    "contact_wrench_rows",
    "mode_dynamics",
    "mode_of_twist",
    "mode_program",
    "mode_state",
    "mode_wrench_cone",
    "solve_mode",
]


def PlanarBody(  # the deprecated class name, kept callable for one release
    mass: float,
    inertia: float,
    contacts: Sequence[Contact],
    com: ArrayLike = (0.0, 0.0),
) -> RigidBody:
    """Deprecated: a planar :class:`mechmanip.RigidBody` with contacts (world frame).

    ``PlanarBody(m, I, contacts, com)`` is ``RigidBody(m, I, com=com,
    contacts=contacts)``; it warns, and goes in the next release.

    Examples
    --------
    >>> import warnings
    >>> from mechmanip.contact import Contact
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore", DeprecationWarning)
    ...     b = PlanarBody(2.0, 0.5, [Contact([0, -1], [0, 1])])
    >>> type(b).__name__, b.radius_of_gyration
    ('RigidBody', 0.5)
    """
    warnings.warn(
        "mechmanip.lcp.modes.PlanarBody is deprecated; use mechmanip.RigidBody(mass, inertia, "
        "com=com, contacts=contacts) (the old name goes in the next release)",
        DeprecationWarning,
        stacklevel=2,
    )
    return as_mode_body(RigidBody(mass, inertia, com=com, contacts=tuple(contacts)))


__getattr__ = module_getattr(
    "mechmanip.lcp.modes", {"DynamicsStatus": ("mechmanip.results", "Status")}
)
