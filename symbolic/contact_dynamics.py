"""Planar single-contact dynamics in closed form: contact modes and their consistency.

Mason 2001, section 8.8. A planar body of mass m and angular inertia I (about
its centre of mass) touches a horizontal surface at a point ``r`` from its
centre of mass (``r = pc - p0``). Newton's laws and the kinematics of the
contact point give its acceleration (eq. 8.109-8.114)

.. math::

    \\ddot p_c = \\frac{f + f_a}{m} + \\frac{r \\times f + n_a}{I}\\, k \\times r
    - \\dot\\theta^2 r

with ``f`` the contact force, ``(f_a, n_a)`` the applied force and moment, and
``k x r = (-r_y, r_x)``. Coordinates: x along the surface (tangent), y the
contact normal (pointing into the body). Each contact mode (``s`` separate,
``l`` left sliding with friction ``+mu fn``, ``r`` right sliding with friction
``-mu fn``, ``f`` fixed) fixes enough unknowns to solve for the contact force;
the mode is consistent when the force and acceleration satisfy its
inequalities. For the sliding rod the left-sliding mode needs (eq. 8.126-8.127)

.. math:: \\frac1m + \\frac{l^2 \\cos\\theta}{I} (\\cos\\theta - \\mu \\sin\\theta) > 0,

i.e. ``1/m + l^2 cos(theta) cos(theta + phi) / (I cos(phi)) > 0`` with the
friction angle ``phi = atan(mu)``.

Examples
--------
>>> import sympy as sp
>>> from mechmanip.symbolic.contact_dynamics import sliding_rod_consistency
>>> c = sliding_rod_consistency(1, 1, 4, sp.pi / 6, sp.tan(sp.rad(75)))
>>> bool(c < 0)
True
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import sympy as sp

from mechmanip.errors import ValidationError
from mechmanip.symbolic._checks import column_vector

__all__ = [
    "MODES",
    "ContactModeSolution",
    "planar_contact_acceleration",
    "single_contact_mode",
    "sliding_rod",
    "sliding_rod_consistency",
    "standing_rod",
]

#: Contact modes of one planar contact (section 8.10 naming).
MODES: tuple[str, ...] = ("s", "l", "r", "f")


def _vec2(v: Any, name: str) -> sp.ImmutableMatrix:
    return column_vector(v, 2, name)


def _positive(x: Any, name: str) -> sp.Expr:
    e = sp.sympify(x)
    if e.is_number and not e.is_positive:
        raise ValidationError(f"Expected {name} > 0, got {e}")
    return e


def planar_contact_acceleration(
    mass: Any,
    inertia: Any,
    r: Any,
    omega: Any,
    contact_force: Any,
    applied_force: Any = (0, 0),
    applied_moment: Any = 0,
) -> sp.ImmutableMatrix:
    """Acceleration of a body's contact point under contact and applied loads (eq. 8.114).

    Parameters
    ----------
    mass, inertia : sympy expressions
        Mass m and angular inertia I about the centre of mass (positive).
    r : sympy 2-vector
        Contact point relative to the centre of mass, ``pc - p0``.
    omega : sympy expression
        Angular velocity ``theta'``.
    contact_force : sympy 2-vector
        Force f applied to the body at the contact point.
    applied_force, applied_moment : sympy 2-vector and expression
        Other loads (e.g. gravity ``(0, -m g)``) at the centre of mass.

    Returns
    -------
    sympy.ImmutableMatrix, shape (2, 1)

    Examples
    --------
    >>> import sympy as sp
    >>> planar_contact_acceleration(1, 1, [1, 0], 0, [0, 1]).T
    Matrix([[0, 2]])
    """
    m, Iz = _positive(mass, "mass"), _positive(inertia, "inertia")
    rv, f = _vec2(r, "r"), _vec2(contact_force, "contact_force")
    fa = _vec2(applied_force, "applied_force")
    w = sp.sympify(omega)
    moment = rv[0] * f[1] - rv[1] * f[0] + sp.sympify(applied_moment)
    alpha = moment / Iz
    acc = (f + fa) / m + alpha * sp.Matrix([-rv[1], rv[0]]) - w**2 * rv
    return sp.ImmutableMatrix(acc.applyfunc(sp.expand))


@dataclass(frozen=True, slots=True)
class ContactModeSolution:
    """The contact force and contact-point acceleration of one hypothesised mode.

    Attributes
    ----------
    mode : str
        ``"s"``, ``"l"``, ``"r"`` or ``"f"``.
    force : sympy.ImmutableMatrix, shape (2, 1)
        Contact force ``(ft, fn)``.
    acceleration : sympy.ImmutableMatrix, shape (2, 1)
        Contact-point acceleration ``(at, an)``.
    conditions : tuple of sympy expressions
        Expressions that must be ``>= 0`` (``> 0`` for strict ones named in
        :attr:`strict`) for the mode to be consistent.
    strict : tuple of bool
        Which conditions are strict.
    consistent : bool or None
        Whether all conditions hold (None when they depend on free symbols, or
        when the mode's equations are singular).

    Examples
    --------
    >>> import sympy as sp
    >>> s = single_contact_mode("s", 1, 1, [0, -1], 0, 0, applied_force=[0, -1])
    >>> s.conditions, s.consistent
    ((-1,), False)
    """

    mode: str
    force: sp.ImmutableMatrix
    acceleration: sp.ImmutableMatrix
    conditions: tuple[sp.Expr, ...]
    strict: tuple[bool, ...]
    consistent: bool | None


def _verdict(conds: Sequence[sp.Expr], strict: Sequence[bool]) -> bool | None:
    out = True
    for c, s in zip(conds, strict, strict=True):
        c = sp.simplify(c)
        if c.free_symbols or not c.is_number:
            return None
        v = float(c)
        ok = v > 0 if s else v >= 0
        out = out and ok
    return out


def single_contact_mode(
    mode: str,
    mass: Any,
    inertia: Any,
    r: Any,
    omega: Any,
    mu: Any,
    *,
    applied_force: Any = (0, 0),
    applied_moment: Any = 0,
    at_rest: bool = False,
) -> ContactModeSolution:
    """Solve one contact mode of a planar body touching a horizontal surface (section 8.8).

    - ``"s"``: no force; consistent when the contact accelerates away (an > 0).
    - ``"l"`` (moving left, ct' < 0): ``f = fn (mu, 1)``, an = 0; needs fn >= 0
      (fn = 0 is a grazing slide).
    - ``"r"`` (moving right): ``f = fn (-mu, 1)``, an = 0; needs fn >= 0.
    - ``"f"`` (fixed): ``a = 0``; needs fn >= 0 and ``|ft| <= mu fn``.

    With ``at_rest=True`` the contact point starts at rest, so a sliding mode
    also needs its tangential acceleration in the sliding direction
    (``at < 0`` for ``l``, ``at > 0`` for ``r``).

    Parameters
    ----------
    mode : {"s", "l", "r", "f"}
        The hypothesised mode.
    mass, inertia : sympy expressions
        Mass and angular inertia about the centre of mass.
    r : sympy 2-vector
        Contact point relative to the centre of mass.
    omega : sympy expression
        Angular velocity.
    mu : sympy expression
        Coulomb friction coefficient (>= 0).
    applied_force, applied_moment : optional
        Loads at the centre of mass.
    at_rest : bool
        Whether the contact point is at rest (default False: already sliding).

    Returns
    -------
    ContactModeSolution

    Raises
    ------
    ValidationError
        For an unknown mode or negative friction.

    Examples
    --------
    >>> import sympy as sp
    >>> sol = single_contact_mode("f", 1, 1, [0, -1], 0, 1, applied_force=[0, -1])
    >>> sol.force.T, sol.consistent
    (Matrix([[0, 1]]), True)
    """
    if mode not in MODES:
        raise ValidationError(f"Expected mode in {MODES}, got {mode!r}")
    muv = sp.sympify(mu)
    if muv.is_number and muv.is_negative:
        raise ValidationError(f"Expected friction coefficient mu >= 0, got {muv}")
    ft, fn = sp.symbols("f_t f_n", real=True)

    def acc(f: sp.Matrix) -> sp.ImmutableMatrix:
        return planar_contact_acceleration(
            mass, inertia, r, omega, f, applied_force, applied_moment
        )

    if mode == "s":
        f = sp.ImmutableMatrix([0, 0])
        a = acc(f)
        conds: tuple[sp.Expr, ...] = (a[1],)
        strict: tuple[bool, ...] = (True,)
        return ContactModeSolution(mode, f, a, conds, strict, _verdict(conds, strict))
    if mode in ("l", "r"):
        sign = 1 if mode == "l" else -1
        ftrial = sp.Matrix([sign * muv * fn, fn])
        sol = sp.solve(acc(ftrial)[1], fn, dict=True)
        if not sol:
            f = sp.ImmutableMatrix(ftrial.subs(fn, sp.nan))
            return ContactModeSolution(mode, f, acc(sp.zeros(2, 1)), (), (), None)
        fnv = sp.simplify(sol[0][fn])
        f = sp.ImmutableMatrix(ftrial.subs(fn, fnv))
        a = acc(f)
        conds = (fnv,)
        strict = (False,)
        if at_rest:  # starting to slide: the tangential acceleration must agree
            conds = (fnv, -sign * a[0])
            strict = (False, True)
        return ContactModeSolution(mode, f, a, conds, strict, _verdict(conds, strict))
    sol = sp.solve(list(acc(sp.Matrix([ft, fn]))), [ft, fn], dict=True)
    if not sol:
        f = sp.ImmutableMatrix([sp.nan, sp.nan])
        return ContactModeSolution(mode, f, acc(sp.zeros(2, 1)), (), (), None)
    f = sp.ImmutableMatrix([sp.simplify(sol[0][ft]), sp.simplify(sol[0][fn])])
    conds = (f[1], muv * f[1] - f[0], muv * f[1] + f[0])
    strict = (False, False, False)
    return ContactModeSolution(mode, f, acc(f), conds, strict, _verdict(conds, strict))


def sliding_rod_consistency(
    mass: Any, inertia: Any, half_length: Any, theta: Any, mu: Any
) -> sp.Expr:
    """The factor that must be positive for the sliding rod's left-sliding mode (eq. 8.126-8.127).

    ``1/m + l**2 cos(theta) (cos(theta) - mu sin(theta)) / I``; with the friction
    angle ``phi = atan(mu)`` this is the book's ``1/m + l**2 cos(theta)
    cos(theta + phi) / (I cos(phi))``. The normal force of left sliding is
    ``g`` divided by this factor, so a non-positive value means no contact mode
    works (frictional inconsistency, figure 8.6).

    Parameters
    ----------
    mass, inertia : sympy expressions
        m and I about the centre of mass.
    half_length : sympy expression
        l, the distance from the centre of mass to the contact end.
    theta : sympy expression
        Angle of the rod above the surface (radians).
    mu : sympy expression
        Friction coefficient.

    Returns
    -------
    sympy.Expr

    Examples
    --------
    >>> import sympy as sp
    >>> m, I, l, t, mu = sp.symbols("m I l theta mu", positive=True)
    >>> sliding_rod_consistency(m, I, l, t, mu)
    1/m + l**2*(-mu*sin(theta) + cos(theta))*cos(theta)/I
    """
    m, Iz = _positive(mass, "mass"), _positive(inertia, "inertia")
    length = _positive(half_length, "l")
    t, muv = sp.sympify(theta), sp.sympify(mu)
    return 1 / m + length**2 * sp.cos(t) * (sp.cos(t) - muv * sp.sin(t)) / Iz


def sliding_rod(
    mass: Any, inertia: Any, half_length: Any, theta: Any, mu: Any, gravity: Any = "g"
) -> dict[str, ContactModeSolution]:
    """The sliding rod of figure 8.5, sliding left without rotating: modes ``s`` and ``l`` (8.8).

    The lower end touches the surface at ``r = -l (cos theta, sin theta)``;
    gravity ``(0, -m g)`` acts at the centre of mass; ``theta' = 0``. Only
    separation and left sliding agree with the initial motion (eq. 8.115-8.118).

    Returns
    -------
    dict
        ``{"s": ..., "l": ...}`` of :class:`ContactModeSolution`.

    Examples
    --------
    >>> import sympy as sp
    >>> modes = sliding_rod(1, 1, 4, sp.pi / 6, sp.tan(sp.rad(75)), 9.81)
    >>> modes["s"].consistent, modes["l"].consistent
    (False, False)
    """
    m = _positive(mass, "mass")
    g = sp.sympify(gravity)
    length = _positive(half_length, "l")
    t = sp.sympify(theta)
    r = [-length * sp.cos(t), -length * sp.sin(t)]
    fa = [0, -m * g]
    return {
        mode: single_contact_mode(mode, m, inertia, r, 0, mu, applied_force=fa)
        for mode in ("s", "l")
    }


def standing_rod(
    mass: Any, inertia: Any, half_length: Any, theta: Any, mu: Any, gravity: Any = "g"
) -> dict[str, ContactModeSolution]:
    """The motionless rod of figure 8.7 with gravity along -x: modes ``s``, ``l`` and ``f`` (8.8).

    Gravity ``(-m g, 0)`` (eq. 8.128-8.131), contact at ``r = -l (cos theta,
    sin theta)``, everything at rest. Separation fails (no normal acceleration);
    left sliding works with zero contact force (the rod skims the surface); the
    fixed mode needs ``fn = g m^2 l^2 sin(theta) cos(theta) / (I + m l^2) > 0``
    and ``ft / fn <= mu``. When both work the problem is indeterminate.

    Returns
    -------
    dict
        ``{"s": ..., "l": ..., "f": ...}`` of :class:`ContactModeSolution`.

    Examples
    --------
    >>> import sympy as sp
    >>> modes = standing_rod(1, 1, 4, sp.pi / 6, sp.tan(sp.rad(75)), 9.81)
    >>> [modes[k].consistent for k in ("s", "l", "f")]
    [False, True, True]
    """
    m = _positive(mass, "mass")
    g = sp.sympify(gravity)
    length = _positive(half_length, "l")
    t = sp.sympify(theta)
    r = [-length * sp.cos(t), -length * sp.sin(t)]
    fa = [-m * g, 0]
    return {
        mode: single_contact_mode(mode, m, inertia, r, 0, mu, applied_force=fa, at_rest=True)
        for mode in ("s", "l", "f")
    }
