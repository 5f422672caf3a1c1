"""Book systems shared by the tests, the tour and the notebooks.

Each function returns fresh SymPy objects: coordinates and vector fields (or
constraint rows) of a system from Mason 2001.

Examples
--------
>>> from mechmanip.symbolic.examples import unicycle
>>> sys = unicycle()
>>> [str(s) for s in sys.q]
['x', 'y', 'theta']
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

__all__ = [
    "KinematicSystem",
    "kinematic_car",
    "unicycle",
    "unsteered_cart",
]


@dataclass(frozen=True, slots=True)
class KinematicSystem:
    """Coordinates, Pfaffian constraint rows and the vector fields they allow.

    Attributes
    ----------
    name : str
        What the system is.
    q : tuple of sympy.Symbol
        Configuration coordinates.
    constraints : sympy.ImmutableMatrix, shape (k, n)
        Pfaffian rows ``W(q)`` with ``W qdot = 0``.
    fields : tuple of sympy.ImmutableMatrix
        Vector fields spanning the allowed velocities.
    reference : str
        Where the book treats it.

    Examples
    --------
    >>> unicycle().constraints
    Matrix([[sin(theta), -cos(theta), 0]])
    """

    name: str
    q: tuple[sp.Symbol, ...]
    constraints: sp.ImmutableMatrix
    fields: tuple[sp.ImmutableMatrix, ...]
    reference: str


def unicycle() -> KinematicSystem:
    """The unicycle (ice skate): g1 = (0, 0, 1) turning, g2 = (cos t, sin t, 0) rolling.

    Mason 2001, eq. 2.9 and 2.14-2.15; its constraint is ``x' sin t - y' cos t = 0``.

    Examples
    --------
    >>> unicycle().fields[1].T
    Matrix([[cos(theta), sin(theta), 0]])
    """
    x, y, t = sp.symbols("x y theta", real=True)
    return KinematicSystem(
        "unicycle",
        (x, y, t),
        sp.ImmutableMatrix([[sp.sin(t), -sp.cos(t), 0]]),
        (sp.ImmutableMatrix([0, 0, 1]), sp.ImmutableMatrix([sp.cos(t), sp.sin(t), 0])),
        "section 2.5, eq. 2.9, 2.14-2.20",
    )


def unsteered_cart() -> KinematicSystem:
    """The unsteered cart: ``x' sin t - y' cos t = 0`` and ``t' = 0`` (holonomic).

    Mason 2001, eq. 2.10-2.13, figure 2.15.

    Examples
    --------
    >>> unsteered_cart().fields[0].T
    Matrix([[cos(theta), sin(theta), 0]])
    """
    x, y, t = sp.symbols("x y theta", real=True)
    return KinematicSystem(
        "unsteered cart",
        (x, y, t),
        sp.ImmutableMatrix([[sp.sin(t), -sp.cos(t), 0], [0, 0, 1]]),
        (sp.ImmutableMatrix([sp.cos(t), sp.sin(t), 0]),),
        "section 2.5, eq. 2.10-2.13",
    )


def kinematic_car(wheelbase: sp.Expr | float = 1) -> KinematicSystem:
    """The kinematic car in (x, y, theta, phi): drive and steer fields.

    Rear-axle reference point, wheelbase L: drive ``(cos t, sin t, tan(phi)/L, 0)``,
    steer ``(0, 0, 0, 1)``. Two rolling constraints (rear and front wheels do
    not slip sideways). Its accessibility rank is 4 (Mason 2001, section 4.2).

    Parameters
    ----------
    wheelbase : sympy expression or float
        Distance L between the axles (default 1).

    Examples
    --------
    >>> kinematic_car().fields[0].T
    Matrix([[cos(theta), sin(theta), tan(phi), 0]])
    """
    x, y, t, phi = sp.symbols("x y theta phi", real=True)
    L = sp.sympify(wheelbase)
    W = sp.ImmutableMatrix(
        [
            [sp.sin(t), -sp.cos(t), 0, 0],
            [sp.sin(t + phi), -sp.cos(t + phi), -L * sp.cos(phi), 0],
        ]
    )
    drive = sp.ImmutableMatrix([sp.cos(t), sp.sin(t), sp.tan(phi) / L, 0])
    steer = sp.ImmutableMatrix([0, 0, 0, 1])
    return KinematicSystem("kinematic car", (x, y, t, phi), W, (drive, steer), "section 4.2")
