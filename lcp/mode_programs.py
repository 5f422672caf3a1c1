"""The linear conditions of one contact mode: Newton-Euler and Coulomb per contact (section 8.8).

Mason 2001, section 8.8. For a planar body (:class:`mechmanip.RigidBody` with
contacts) at rest, or moving with a given twist, under an applied wrench, a
hypothesised contact mode fixes which contact forces act and which contact
accelerations vanish:

* ``s``: no force; if the contact is touching (its point is not already
  moving away), normal acceleration strictly positive;
* ``l``/``r``: a force ``fn (n +/- mu t_r)`` on the friction-cone edge that
  opposes the sliding, ``fn >= 0``, zero normal acceleration and, when the
  contact point starts to slide from rest, tangential acceleration strictly in
  the sliding direction;
* ``f``: zero contact acceleration and a force in the friction cone,
  ``|ft| <= mu fn``.

With Newton's equations about the centre of mass, ``m a_c = F + sum f_i`` and
``I alpha = N_c + sum r_i x f_i`` (eqs. 8.109-8.114, the contact point's
acceleration including the centripetal ``-omega^2 r``), these are linear
equalities, inequalities and strict inequalities in ``x = (a_c, alpha,
forces)``: a :class:`ModeProgram`, built by :func:`mode_program` from a
:class:`ModeState` (:func:`mode_state`). :func:`mechmanip.lcp.mode_consistency.solve_mode`
decides them.

Examples
--------
A disc on a floor pushed sideways: the right-sliding programme has Newton's
three equations and the zero normal acceleration, and one force variable:

>>> from mechmanip.body import RigidBody
>>> from mechmanip.contact import Contact
>>> disc = RigidBody(1.0, 0.5, contacts=[Contact([0.0, -1.0], [0.0, 1.0], mu=0.5)])
>>> prog = mode_program(mode_state(disc, [2.0, -1.0, 0.0]), "r")
>>> prog.eq.shape, prog.gt.shape
((4, 4), (1, 4))
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.body import RigidBody
from mechmanip.contact import Contact
from mechmanip.errors import ValidationError
from mechmanip.geometry import cross2, perp
from mechmanip.lcp.mode_arrangement import as_mode_body, check_mode
from mechmanip.tolerances import MODE_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_vector, frozen_copy

__all__ = ["ModeProgram", "ModeState", "mode_program", "mode_state"]


def _right(n: FloatArray) -> FloatArray:
    return np.asarray(-perp(n))


def _shift(c: FloatArray) -> FloatArray:
    """``X`` mapping a twist about the origin to the same twist about ``c``."""
    return np.array([[1.0, 0.0, -c[1]], [0.0, 1.0, c[0]], [0.0, 0.0, 1.0]])


@dataclass(frozen=True, slots=True, eq=False)
class ModeState(ArrayValue):
    """A body's load and motion, as the mode programmes need them (about the centre of mass).

    Attributes
    ----------
    body : RigidBody
    wrench : numpy.ndarray, shape (3,)
        Applied wrench with its moment about the centre of mass.
    omega : float
        Angular velocity.
    offsets : numpy.ndarray, shape (k, 2)
        Contact points relative to the centre of mass.
    options : tuple of str
        The letters each contact's velocity allows: ``"s"`` (separating),
        ``"sr"``/``"sl"`` (sliding), ``"slrf"`` (at rest).
    load : float
        The scale of the load (force units): the largest of the applied force,
        the applied moment over the radius of gyration and the centripetal
        force; 1 when all vanish.

    Examples
    --------
    >>> from mechmanip.body import RigidBody
    >>> from mechmanip.contact import Contact
    >>> rod = RigidBody(1.0, 1.0, contacts=[Contact([0.0, -1.0], [0.0, 1.0])])
    >>> mode_state(rod, [0.0, -9.81, 0.0], velocity=[1.0, 0.0, 0.0]).options
    ('sr',)
    """

    body: RigidBody
    wrench: FloatArray
    omega: float
    offsets: FloatArray
    options: tuple[str, ...]
    load: float

    def __post_init__(self) -> None:
        self._freeze_arrays()


def mode_state(
    body: RigidBody,
    wrench: ArrayLike,
    velocity: ArrayLike | None = None,
    *,
    atol: float = MODE_ATOL,
) -> ModeState:
    """The load about the centre of mass and the letters each contact's velocity allows.

    Parameters
    ----------
    body : RigidBody
        Planar, with contacts (world frame).
    wrench : array_like, shape (3,)
        Applied wrench ``(fx, fy, n)``, moment about the origin.
    velocity : array_like, shape (3,), optional
        The body's twist about the origin (default at rest).
    atol : float
        Relative tolerance of the zero tests of the contact speeds.

    Returns
    -------
    ModeState

    Raises
    ------
    ValidationError
        For a contact approaching its surface (an impact, not a contact mode).

    Examples
    --------
    >>> from mechmanip.body import RigidBody
    >>> from mechmanip.contact import Contact
    >>> b = RigidBody(2.0, 0.5, com=[1.0, 0.0], contacts=[Contact([0.0, 0.0], [0.0, 1.0])])
    >>> s = mode_state(b, [0.0, -1.0, 0.0])
    >>> s.wrench, s.options, s.load
    (array([ 0., -1.,  1.]), ('slrf',), 2.0)
    """
    body = as_mode_body(body)
    w = as_vector(wrench, 3, name="applied wrench (fx, fy, n)")
    c = body.com
    wc = np.array([w[0], w[1], w[2] - float(cross2(c, w[:2]))])
    v = np.zeros(3) if velocity is None else as_vector(velocity, 3, name="velocity twist")
    vc = _shift(c) @ v
    omega = float(vc[2])
    r = np.array([ct.point - c for ct in body.contacts])
    u = vc[None, :2] + omega * perp(r)
    opts = []
    scale = max(1.0, float(np.abs(u).max()), abs(omega) * float(np.abs(r).max()))
    for i, ct in enumerate(body.contacts):
        un, ut = float(ct.normal @ u[i]), float(_right(ct.normal) @ u[i])
        if un < -atol * scale:
            raise ValidationError(
                f"Expected contact {i} not to approach its surface (normal speed {un:g} < 0): "
                "an approaching contact is an impact, not a contact mode"
            )
        if un > atol * scale:
            opts.append("s")
        elif abs(ut) > atol * scale:
            opts.append("s" + ("r" if ut > 0 else "l"))
        else:
            opts.append("slrf")
    # scale forces by the load so that the tolerances are relative
    load = max(
        float(np.abs(wc[:2]).max()),
        abs(float(wc[2])) / body.radius_of_gyration,
        body.mass * omega**2 * float(np.abs(r).max()),
    )
    return ModeState(body, wc, omega, r, tuple(opts), load if load > 0.0 else 1.0)


@dataclass(frozen=True, slots=True, eq=False)
class ModeProgram(ArrayValue):
    """The linear conditions of a contact mode in ``x = (a_c, alpha, force variables)``.

    ``eq @ x = beq``, ``ge @ x >= bge`` and ``gt @ x > bgt`` (the strict
    inequalities); ``fmap`` (shape ``(k, 2, n_forces)``) maps the force
    variables to the ``k`` contact forces (world frame).

    Examples
    --------
    >>> from mechmanip.body import RigidBody
    >>> from mechmanip.contact import Contact
    >>> b = RigidBody(1.0, 1.0, contacts=[Contact([0.0, -1.0], [0.0, 1.0], mu=1.0)])
    >>> p = mode_program(mode_state(b, [0.0, -1.0, 0.0]), "f")
    >>> p.eq.shape, p.ge.shape, p.gt.shape, p.fmap.shape
    ((5, 5), (3, 5), (0, 5), (1, 2, 2))
    """

    mode: str
    eq: FloatArray
    beq: FloatArray
    ge: FloatArray
    bge: FloatArray
    gt: FloatArray
    bgt: FloatArray
    fmap: FloatArray

    def __post_init__(self) -> None:
        self._freeze_arrays()


def _force_columns(body: RigidBody, mode: str) -> tuple[list[FloatArray], list[int]]:
    """World directions of the force variables and the contact each belongs to: one
    friction-cone edge (opposing the sliding) for ``l``/``r``, the normal and right tangent
    for ``f``, none for ``s``."""
    cols: list[FloatArray] = []
    owner: list[int] = []
    for i, (ct, letter) in enumerate(zip(body.contacts, mode, strict=True)):
        n, tr = ct.normal, _right(ct.normal)
        if letter in "lr":
            cols.append(n + (ct.mu if letter == "l" else -ct.mu) * tr)
            owner.append(i)
        elif letter == "f":
            cols.extend((n, tr))
            owner.extend((i, i))
    return cols, owner


@dataclass(slots=True)
class _Rows:
    """The rows of a :class:`ModeProgram` as they are collected, in ``x = (a_c, forces)``."""

    size: int
    eq: list[FloatArray] = field(default_factory=list)
    beq: list[float] = field(default_factory=list)
    ge: list[FloatArray] = field(default_factory=list)
    bge: list[float] = field(default_factory=list)
    gt: list[FloatArray] = field(default_factory=list)
    bgt: list[float] = field(default_factory=list)

    def unit(self, j: int, value: float = 1.0) -> FloatArray:
        """The row selecting force variable ``j`` (times ``value``)."""
        row = np.zeros(self.size)
        row[3 + j] = value
        return row

    def program(self, mode: str, fmap: FloatArray) -> ModeProgram:
        def arr(rows: list[FloatArray]) -> FloatArray:
            return np.array(rows).reshape(len(rows), self.size)

        return ModeProgram(
            mode, arr(self.eq), np.array(self.beq), arr(self.ge), np.array(self.bge),
            arr(self.gt), np.array(self.bgt), fmap,
        )  # fmt: skip


def _acceleration_row(
    size: int, r: FloatArray, omega: float, d: FloatArray
) -> tuple[FloatArray, float]:
    """Row and constant of the acceleration along ``d`` of the body point at offset ``r``
    from the centre of mass: ``d . (a_c + alpha k x r - omega^2 r)`` (eq. 8.114)."""
    row = np.zeros(size)
    row[:3] = [d[0], d[1], r[0] * d[1] - r[1] * d[0]]
    return row, -(omega**2) * float(d @ r)


def _newton_rows(
    body: RigidBody, cols: list[FloatArray], owner: list[int], r: FloatArray
) -> FloatArray:
    """Newton-Euler about the centre of mass: ``m a - sum f = F``, ``I alpha - sum r x f = N``."""
    newton = np.zeros((3, 3 + len(cols)))
    newton[:, :3] = np.diag([body.mass, body.mass, body.moment])
    for j, (d, i) in enumerate(zip(cols, owner, strict=True)):
        newton[:, 3 + j] = -np.array([d[0], d[1], r[i][0] * d[1] - r[i][1] * d[0]])
    return newton


def _sliding_rows(
    rows: _Rows, ct: Contact, letter: str, j: int, r: FloatArray, omega: float, resting: bool
) -> None:
    """``l``/``r`` with force variable ``j``: zero normal acceleration, ``fn >= 0``, and, when
    starting to slide from rest, tangential acceleration strictly in the sliding direction."""
    n, tr = ct.normal, _right(ct.normal)
    rn, cn = _acceleration_row(rows.size, r, omega, n)
    rows.eq.append(rn)
    rows.beq.append(-cn)
    rows.ge.append(rows.unit(j))
    rows.bge.append(0.0)
    if resting:
        rt, ctt = _acceleration_row(rows.size, r, omega, tr if letter == "r" else -tr)
        rows.gt.append(rt)
        rows.bgt.append(-ctt)


def _fixed_rows(rows: _Rows, ct: Contact, j: int, r: FloatArray, omega: float) -> None:
    """``f`` with force variables ``j`` (normal) and ``j + 1`` (right tangent): zero contact
    acceleration and the force in the friction cone, ``|ft| <= mu fn``, ``fn >= 0``."""
    n, tr = ct.normal, _right(ct.normal)
    rn, cn = _acceleration_row(rows.size, r, omega, n)
    rt, ctt = _acceleration_row(rows.size, r, omega, tr)
    rows.eq.extend((rn, rt))
    rows.beq.extend((-cn, -ctt))
    for sgn in (1.0, -1.0):
        row = rows.unit(j, ct.mu)
        row[3 + j + 1] = -sgn
        rows.ge.append(row)
        rows.bge.append(0.0)
    rows.ge.append(rows.unit(j))
    rows.bge.append(0.0)


def mode_program(state: ModeState, mode: str) -> ModeProgram:
    """The linear conditions of ``mode`` (section 8.8): Newton-Euler, then each contact's rows.

    Parameters
    ----------
    state : ModeState
        From :func:`mode_state`.
    mode : str
        One letter from ``s``, ``l``, ``r``, ``f`` per contact, each allowed by
        its contact's velocity (:attr:`ModeState.options`).

    Returns
    -------
    ModeProgram

    Raises
    ------
    ValidationError
        For a malformed mode or a letter the contact's velocity excludes.

    References
    ----------
    Mason 2001, section 8.8, eqs. 8.109-8.114.

    Examples
    --------
    >>> from mechmanip.body import RigidBody
    >>> from mechmanip.contact import Contact
    >>> b = RigidBody(1.0, 1.0, contacts=[Contact([0.0, -1.0], [0.0, 1.0])])
    >>> mode_program(mode_state(b, [0.0, 1.0, 0.0]), "s").gt   # it must accelerate away
    array([[0., 1., 0.]])
    """
    body = state.body
    mode = check_mode(body, mode)
    for i, (letter, allowed) in enumerate(zip(mode, state.options, strict=True)):
        if letter not in allowed:
            raise ValidationError(
                f"Expected contact {i}'s letter in {allowed!r} (allowed by its velocity), "
                f"got {letter!r}"
            )
    k = len(body.contacts)
    r, omega, opts = state.offsets, state.omega, state.options
    cols, owner = _force_columns(body, mode)
    rows = _Rows(3 + len(cols))
    rows.eq.extend(_newton_rows(body, cols, owner, r))
    rows.beq.extend(state.wrench)
    j = 0
    for i, (ct, letter) in enumerate(zip(body.contacts, mode, strict=True)):
        if letter == "s":
            if opts[i] != "s":  # in touch: it must accelerate away
                rn, cn = _acceleration_row(rows.size, r[i], omega, ct.normal)
                rows.gt.append(rn)
                rows.bgt.append(-cn)
        elif letter in "lr":
            _sliding_rows(rows, ct, letter, j, r[i], omega, resting=opts[i] == "slrf")
            j += 1
        else:
            _fixed_rows(rows, ct, j, r[i], omega)
            j += 2
    fmap = np.zeros((k, 2, len(cols)))
    for jj, (d, i) in enumerate(zip(cols, owner, strict=True)):
        fmap[i, :, jj] = d
    return rows.program(mode, frozen_copy(fmap))
