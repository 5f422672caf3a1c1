"""Point contacts and the wrenches they can apply (Mason 2001, sections 5.3 and 6.1-6.4).

A :class:`Contact` is a point of the body, the unit normal along which the
contact pushes on the body (the body's inward normal), a Coulomb friction
coefficient ``mu >= 0`` and a model:

``frictionless``
    the contact applies ``f = c n`` with ``c >= 0`` (section 5.3);
``coulomb``
    a hard finger: any force in the cone ``|f_t| <= mu f_n`` (section 6.1);
``soft_finger``
    a Coulomb point contact that also resists torsion about the normal up to
    ``torsion * f_n`` (spatial only; ``torsion`` is a length). The two models
    couple friction and torsion differently: the pyramid
    (:meth:`Contact.wrench_generators`) linearly, ``|f_t|_P / mu + |tau| /
    torsion <= f_n`` (``|.|_P`` the pyramid's gauge), the exact cone
    (:meth:`Contact.friction_cone`) elliptically, ``sqrt(|f_t|^2 / mu^2 +
    tau^2 / torsion^2) <= f_n``.

A contact is planar when its point has 2 coordinates and spatial when it has 3.
Planar wrenches are ``(fx, fy, n)``, spatial wrenches ``(f, n0)``.

Examples
--------
>>> from mechmanip.contact import Contact
>>> c = Contact([1.0, 0.0], [-1.0, 0.0], mu=0.5)
>>> c.wrench_generators()
array([[-1. ,  0.5,  0.5],
       [-1. , -0.5, -0.5]])
"""

from __future__ import annotations

import enum
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import overload

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.errors import (
    FrictionError,
    NonFiniteError,
    NormalError,
    ShapeError,
    ValidationError,
)
from mechmanip.geometry import cross2, perp
from mechmanip.tolerances import PYRAMID_EDGES, UNIT_ATOL
from mechmanip.typing import ArrayLike, FloatArray, IntArray
from mechmanip.validation import (
    as_edge_count,
    as_finite_array,
    as_friction,
    as_unit_vector,
    as_unit_vector_stack,
    as_vector,
    as_vector_of_size,
    frozen_copy,
)

__all__ = [
    "Contact",
    "ContactModel",
    "ContactSet",
    "FrictionConeData",
    "planar_cross",
    "stacked_wrench_matrix",
    "tangent_basis",
    "validate_contacts",
    "wrench_matrix",
]


class ContactModel(enum.Enum):
    """How a contact transmits force (Salisbury's taxonomy, figure 4.8, restricted to statics)."""

    FRICTIONLESS = "frictionless"
    COULOMB = "coulomb"
    SOFT_FINGER = "soft_finger"


def planar_cross(a: ArrayLike, b: ArrayLike) -> float:
    """The scalar planar cross product ``ax by - ay bx`` of two 2-vectors.

    :func:`mechmanip.geometry.cross2` for exactly one pair of 2-vectors,
    checked and returned as a float.

    Examples
    --------
    >>> planar_cross([1, 0], [0, 1])
    1.0
    """
    return float(cross2(as_vector(a, 2, name="a"), as_vector(b, 2, name="b")))


def tangent_basis(normal: ArrayLike, *, atol: float = UNIT_ATOL) -> FloatArray:
    """Unit tangents of a unit normal: one row ``(-ny, nx)`` in the plane; two rows
    ``(t1, t2)`` in space with ``(t1, t2, n)`` right-handed.

    The spatial ``t1`` is built from the coordinate axis least aligned with
    ``n``, so the basis is well conditioned for every normal.

    Examples
    --------
    >>> tangent_basis([0.0, 1.0])
    array([[-1.,  0.]])
    >>> t = tangent_basis([0.0, 0.0, 1.0])
    >>> bool(np.allclose(np.cross(t[0], t[1]), [0, 0, 1]))
    True
    """
    n = as_vector_of_size(normal, (2, 3), name="normal")
    if n.shape == (2,):
        u = as_unit_vector(n, 2, name="normal", atol=atol)
        return perp(u)[None, :]
    u = as_unit_vector(n, 3, name="normal", atol=atol)
    axis = np.zeros(3)
    axis[int(np.argmin(np.abs(u)))] = 1.0
    t1 = np.cross(axis, u)
    t1 /= float(np.linalg.norm(t1))
    t2 = np.cross(u, t1)
    return np.vstack((t1, t2))


@dataclass(frozen=True, slots=True, eq=False)
class FrictionConeData(ArrayValue):
    """An exact friction cone as a linear image of a second-order cone.

    The contact wrenches are ``basis @ y`` for ``y`` in the second-order cone
    ``Q^m = {y : ||y[1:]|| <= y[0]}`` (for ``m = 1``, ``y[0] >= 0``).
    ``y[0]`` is the normal force; ``y[1:]`` are the tangential force and, for
    soft fingers, torsion, scaled by ``mu`` (and ``torsion``) into the columns.

    Attributes
    ----------
    basis : numpy.ndarray, shape (d, m)
        Columns: normal wrench, then ``mu`` times the tangent wrenches, then
        ``torsion`` times the pure normal couple (soft finger).

    Examples
    --------
    >>> cone = Contact([0.0, 0.0, 0.0], [0.0, 0.0, 1.0], mu=0.5).friction_cone()
    >>> wrench = cone.basis @ [1.0, 1.0, 0.0]      # on the cone boundary
    >>> float(np.hypot(*wrench[:2]) / wrench[2])   # |f_t| / f_n = mu
    0.5
    """

    basis: FloatArray

    @property
    def size(self) -> int:
        """The cone dimension ``m``."""
        return int(self.basis.shape[1])


@dataclass(frozen=True, slots=True, init=False, eq=False)
class Contact(ArrayValue):
    """A point contact on a rigid body (planar or spatial).

    Parameters
    ----------
    point : array_like, shape (2,) or (3,)
        Contact point in the body's (or world) frame.
    normal : array_like, same shape
        Unit normal along which the contact pushes on the body. It is checked,
        not normalised; use :meth:`from_direction` to normalise.
    mu : float
        Coulomb friction coefficient, ``>= 0``. Must be 0 for frictionless.
    model : ContactModel or str
        ``"frictionless"``, ``"coulomb"`` (default) or ``"soft_finger"``.
    torsion : float
        Soft-finger torsional friction coefficient (a length): the torsional
        moment is at most ``torsion * f_n``. Only for ``soft_finger``.

    Raises
    ------
    ShapeError, NonFiniteError
        For malformed points or normals.
    NormalError
        For a zero or non-unit normal.
    FrictionError
        For negative, NaN or infinite ``mu``.
    ValidationError
        For inconsistent combinations (frictionless with ``mu > 0``, planar
        soft fingers, torsion without a soft finger).

    Examples
    --------
    >>> Contact([0, 0, 0], [0, 0, 1], mu=0.3).dim
    3
    >>> Contact([0, 0], [0, 2])
    Traceback (most recent call last):
    ...
    mechmanip.errors.NormalError: Expected normal to be a unit vector, got norm 2
    """

    point: FloatArray
    normal: FloatArray
    mu: float
    model: ContactModel
    torsion: float
    _cache: dict[tuple[int, bool], FloatArray] = field(repr=False, compare=False)

    def __init__(
        self,
        point: ArrayLike,
        normal: ArrayLike,
        mu: float = 0.0,
        model: ContactModel | str = ContactModel.COULOMB,
        torsion: float = 0.0,
    ) -> None:
        p = as_vector_of_size(point, (2, 3), name="point")
        n = as_unit_vector(normal, p.shape[0], name="normal")
        mu = as_friction(mu, name="mu")
        try:
            model = ContactModel(model)
        except ValueError:
            options = ", ".join(repr(m.value) for m in ContactModel)
            raise ValidationError(f"Expected model to be one of {options}, got {model!r}") from None
        torsion = as_friction(torsion, name="torsion")
        if model is ContactModel.FRICTIONLESS and mu != 0.0:
            raise ValidationError(
                f"Expected mu = 0 for a frictionless contact, got mu = {mu:g}; "
                "use model='coulomb' for a frictional contact"
            )
        if model is ContactModel.SOFT_FINGER and p.shape[0] == 2:
            raise ValidationError(
                "Expected a spatial point for a soft-finger contact: in the plane, torsion "
                "about the in-plane normal is out of the plane; use model='coulomb'"
            )
        if torsion != 0.0 and model is not ContactModel.SOFT_FINGER:
            raise ValidationError(
                f"Expected torsion = 0 unless model='soft_finger', got torsion = {torsion:g}"
            )
        object.__setattr__(self, "point", frozen_copy(p))
        object.__setattr__(self, "normal", frozen_copy(n))
        object.__setattr__(self, "mu", mu)
        object.__setattr__(self, "model", model)
        object.__setattr__(self, "torsion", torsion)
        # generators are computed once per (edges, inscribed) and shared read-only
        object.__setattr__(self, "_cache", {})

    @classmethod
    def from_direction(
        cls,
        point: ArrayLike,
        direction: ArrayLike,
        mu: float = 0.0,
        model: ContactModel | str = ContactModel.COULOMB,
        torsion: float = 0.0,
    ) -> Contact:
        """A contact whose normal is ``direction`` normalised (zero is rejected).

        Examples
        --------
        >>> Contact.from_direction([0, 0], [0, 5]).normal
        array([0., 1.])
        """
        d = as_vector_of_size(direction, (2, 3), name="direction")
        length = float(np.linalg.norm(d))
        if length == 0.0:
            raise NormalError("Expected a non-zero normal direction, got the zero vector")
        return cls(point, d / length, mu, model, torsion)

    @classmethod
    def frictionless(cls, point: ArrayLike, normal: ArrayLike) -> Contact:
        """A frictionless contact.

        Examples
        --------
        >>> Contact.frictionless([0, 0], [1, 0]).wrench_generators()
        array([[1., 0., 0.]])
        """
        return cls(point, normal, 0.0, ContactModel.FRICTIONLESS)

    @property
    def dim(self) -> int:
        """2 for a planar contact, 3 for a spatial one."""
        return int(self.point.shape[0])

    @property
    def is_planar(self) -> bool:
        """Whether the contact is planar."""
        return self.dim == 2

    @property
    def wrench_dim(self) -> int:
        """Dimension of wrench space: 3 planar, 6 spatial."""
        return 3 if self.is_planar else 6

    @property
    def friction_angle(self) -> float:
        """Half-angle ``atan(mu)`` of the friction cone (section 6.1)."""
        return math.atan(self.mu)

    def tangents(self) -> FloatArray:
        """Unit tangent rows (see :func:`tangent_basis`)."""
        return tangent_basis(self.normal)

    def force_wrench(self, force: ArrayLike) -> FloatArray:
        """The wrench of a force applied at the contact point.

        Planar: ``(fx, fy, px fy - py fx)``; spatial: ``(f, p x f)``.

        Examples
        --------
        >>> Contact([1, 0], [-1, 0]).force_wrench([0, 1])
        array([0., 1., 1.])
        """
        f = as_vector(force, self.dim, name="force")
        p = self.point
        if self.is_planar:
            return np.array([f[0], f[1], float(cross2(p, f))])
        return np.concatenate((f, np.cross(p, f)))

    def normal_wrench(self) -> FloatArray:
        """The wrench of a unit force along the normal (the contact screw, eq. 3.150, 5.12)."""
        return self.force_wrench(self.normal)

    def _torsion_wrench(self) -> FloatArray:
        return np.concatenate((np.zeros(3), self.normal))

    def wrench_generators(
        self, *, edges: int = PYRAMID_EDGES, inscribed: bool = True
    ) -> FloatArray:
        """Generators of the cone of wrenches the contact can apply, one per row.

        * frictionless (or ``mu = 0``): the normal wrench;
        * planar Coulomb: the two friction-cone edges ``n -/+ mu t`` (exact);
        * spatial Coulomb: ``edges`` edges ``n + mu (cos a_i t1 + sin a_i t2)``
          of a pyramid inscribed in the cone (``inscribed=False`` scales ``mu``
          by ``1 / cos(pi / edges)`` to circumscribe it);
        * soft finger: the pyramid edges plus ``n_wrench -/+ torsion (0, n)``,
          the linearised torsional friction.

        Every generator has unit normal component.

        Parameters
        ----------
        edges : int
            Number of pyramid edges for spatial friction cones (``>= 3``);
            default :data:`~mechmanip.tolerances.PYRAMID_EDGES` (8), the one
            default of the model, the statics and the simulator.
        inscribed : bool
            Inscribe (conservative, default) or circumscribe the exact cone.

        Returns
        -------
        numpy.ndarray, shape (k, 3) or (k, 6)

        Examples
        --------
        >>> g = Contact([0, 0, 0], [0, 0, 1], mu=1.0).wrench_generators(edges=4)
        >>> g.shape
        (4, 6)
        """
        as_edge_count(edges)
        return self._cached_generators(int(edges), bool(inscribed)).copy()

    def _cached_generators(self, edges: int, inscribed: bool) -> FloatArray:
        key = (edges, inscribed) if self.dim == 3 else (0, True)
        rows = self._cache.get(key)
        if rows is None:
            rows = frozen_copy(_generators(self, edges, inscribed))
            self._cache[key] = rows
        return rows

    def friction_cone(self) -> FrictionConeData:
        """The exact friction cone as a linear image of a second-order cone.

        Examples
        --------
        >>> Contact([0, 0, 0], [0, 0, 1], mu=0.5).friction_cone().size
        3
        """
        cols = [self.normal_wrench()]
        if self.model is not ContactModel.FRICTIONLESS:
            cols.extend(self.mu * self.force_wrench(t) for t in self.tangents())
            if self.model is ContactModel.SOFT_FINGER:
                cols.append(self.torsion * self._torsion_wrench())
        return FrictionConeData(frozen_copy(np.column_stack(cols)))


def _wrenches_of_forces(point: FloatArray, forces: FloatArray) -> FloatArray:
    """Rows ``(f, p x f)`` (spatial) or ``(fx, fy, px fy - py fx)`` (planar) for rows of forces."""
    if point.shape[0] == 2:
        moments = cross2(point, forces)
        return np.column_stack((forces, moments))
    return np.hstack((forces, np.cross(point, forces)))


def _generators(contact: Contact, edges: int, inscribed: bool) -> FloatArray:
    """Wrench generators of a validated contact (see :meth:`Contact.wrench_generators`)."""
    n = contact.normal
    if contact.model is ContactModel.FRICTIONLESS or (contact.mu == 0.0 and contact.torsion == 0.0):
        return _wrenches_of_forces(contact.point, n[None, :])
    if contact.is_planar:
        t = perp(n)
        return _wrenches_of_forces(
            contact.point, np.vstack((n - contact.mu * t, n + contact.mu * t))
        )
    if contact.mu > 0.0:
        mu = contact.mu if inscribed else contact.mu / math.cos(math.pi / edges)
        t1, t2 = tangent_basis(n)
        a = 2.0 * math.pi * np.arange(edges) / edges
        dirs = n + mu * (np.cos(a)[:, None] * t1 + np.sin(a)[:, None] * t2)
    else:
        dirs = n[None, :]
    rows = _wrenches_of_forces(contact.point, dirs)
    if contact.model is ContactModel.SOFT_FINGER and contact.torsion > 0.0:
        normal = rows[:1] if contact.mu == 0.0 else _wrenches_of_forces(contact.point, n[None, :])
        twist_part = np.concatenate((np.zeros(3), contact.torsion * n))
        rows = np.vstack((rows, normal + twist_part, normal - twist_part))
    return rows


def validate_contacts(contacts: Sequence[Contact]) -> list[Contact]:
    """Check a non-empty sequence of contacts, all planar or all spatial; return it as a list.

    A :class:`ContactSet` (checked when it was built) is accepted as it is and
    returned as its list of contacts.

    Raises
    ------
    ValidationError
        For an empty list, a non-Contact item, or a mixture of planar and spatial contacts.

    Examples
    --------
    >>> len(validate_contacts([Contact([0, 0], [0, 1])]))
    1
    >>> validate_contacts([])
    Traceback (most recent call last):
    ...
    mechmanip.errors.ValidationError: Expected at least one contact, got an empty contact list
    """
    if isinstance(contacts, ContactSet):
        if len(contacts) == 0:
            raise ValidationError("Expected at least one contact, got an empty contact set")
        return contacts.to_contacts()
    items = list(contacts)
    if not items:
        raise ValidationError("Expected at least one contact, got an empty contact list")
    for i, c in enumerate(items):
        if not isinstance(c, Contact):
            raise ValidationError(f"Expected contacts[{i}] to be a Contact, got {type(c).__name__}")
    if len({c.point.shape[0] for c in items}) != 1:
        raise ValidationError("Expected all contacts to be planar or all spatial, got a mixture")
    return items


def wrench_matrix(
    contacts: Sequence[Contact], *, edges: int = PYRAMID_EDGES, inscribed: bool = True
) -> tuple[FloatArray, IntArray]:
    """Stack the wrench generators of several contacts as the columns of ``W``.

    Parameters
    ----------
    contacts : sequence of Contact
        All planar or all spatial.
    edges, inscribed
        See :meth:`Contact.wrench_generators`.

    Returns
    -------
    W : numpy.ndarray, shape (d, K)
        Generator columns (``d = 3`` planar, ``6`` spatial).
    owner : numpy.ndarray of int, shape (K,)
        Index of the contact that owns each column.

    Examples
    --------
    >>> W, owner = wrench_matrix([Contact([1, 0], [-1, 0]), Contact([-1, 0], [1, 0])])
    >>> W.shape, owner.tolist()
    ((3, 2), [0, 1])
    """
    items = validate_contacts(contacts)
    as_edge_count(edges)
    return stacked_wrench_matrix(items, int(edges), bool(inscribed))


def stacked_wrench_matrix(
    items: list[Contact], edges: int, inscribed: bool
) -> tuple[FloatArray, IntArray]:
    """:func:`wrench_matrix` for an already validated contact list (the hot path).

    The caller guarantees a non-empty list of contacts of one dimension and an
    integer ``edges >= 3`` (:func:`~mechmanip.validation.as_edge_count`).

    Examples
    --------
    >>> w, owner = stacked_wrench_matrix([Contact([0, 0], [0, 1], mu=0.5)], 8, True)
    >>> w.shape, owner
    ((3, 2), array([0, 0]))
    """
    key = (edges, inscribed) if items[0].point.shape[0] == 3 else (0, True)
    if any(key not in c._cache for c in items) and all(
        c.model is not ContactModel.SOFT_FINGER for c in items
    ):
        w, owner = _stacked_generators(items, edges, inscribed)
        for i, c in enumerate(items):
            c._cache.setdefault(key, frozen_copy(w[:, owner == i].T))
        return w, owner
    blocks = [c._cached_generators(edges, inscribed) for c in items]
    owner = np.repeat(np.arange(len(blocks), dtype=np.int64), [b.shape[0] for b in blocks])
    return np.vstack(blocks).T.copy(), owner


def _stacked_generators(
    items: list[Contact], edges: int, inscribed: bool
) -> tuple[FloatArray, IntArray]:
    """Vectorised generators of frictionless and Coulomb contacts (the closure hot path)."""
    p = np.array([c.point for c in items])
    n = np.array([c.normal for c in items])
    mu = np.array([0.0 if c.model is ContactModel.FRICTIONLESS else c.mu for c in items])
    return _array_generators(p, n, mu, edges, inscribed)


def _array_generators(
    p: FloatArray, n: FloatArray, mu: FloatArray, edges: int, inscribed: bool
) -> tuple[FloatArray, IntArray]:
    """Generators (columns) and owners of checked arrays of points, unit normals and mu."""
    n_c = p.shape[0]
    frictional = mu > 0.0
    index = np.arange(n_c)
    if p.shape[1] == 2:
        t = perp(n)
        f = np.concatenate((n - mu[:, None] * t, (n + mu[:, None] * t)[frictional]))
        owner = np.concatenate((index, index[frictional]))
        pts = p[owner]
        w = np.vstack((f.T, cross2(pts, f)))
    else:
        scale = 1.0 if inscribed else 1.0 / math.cos(math.pi / edges)
        axis = np.zeros((n_c, 3))
        axis[index, np.argmin(np.abs(n), axis=1)] = 1.0
        t1 = np.cross(axis, n)
        t1 /= np.linalg.norm(t1, axis=1, keepdims=True)
        t2 = np.cross(n, t1)
        a = 2.0 * math.pi * np.arange(edges) / edges
        tang = np.cos(a)[None, :, None] * t1[:, None, :] + np.sin(a)[None, :, None] * t2[:, None, :]
        cone = n[:, None, :] + (scale * mu)[:, None, None] * tang  # (n_c, edges, 3)
        f = np.concatenate((n[~frictional], cone[frictional].reshape(-1, 3)))
        owner = np.concatenate((index[~frictional], np.repeat(index[frictional], edges)))
        order = np.argsort(owner, kind="stable")
        f, owner = f[order], owner[order]
        w = np.vstack((f.T, np.cross(p[owner], f).T))
    if p.shape[1] == 2:
        order = np.argsort(owner, kind="stable")
        w, owner = w[:, order], owner[order]
    return np.ascontiguousarray(w), owner.astype(np.int64)


def _friction_array(value: float | ArrayLike, n: int, name: str) -> FloatArray:
    if np.ndim(value) == 0:
        return np.full(n, as_friction(value, name=name))  # type: ignore[arg-type]
    try:
        arr = as_vector(value, n, name=name)
    except NonFiniteError:
        raise FrictionError(f"Expected {name} to be finite friction coefficients >= 0") from None
    if np.any(arr < 0.0):
        i = int(np.argmax(arr < 0.0))
        raise FrictionError(
            f"Expected {name} to be friction coefficients >= 0, got {name}[{i}] = {arr[i]!r}"
        )
    return arr


@dataclass(frozen=True, slots=True, init=False, eq=False)
class ContactSet(ArrayValue, Sequence[Contact]):
    """Many contacts of one model as arrays: points ``(n, d)``, normals ``(n, d)``, ``mu (n,)``.

    The arrays are checked once (shapes, finiteness, unit normals, ``mu >= 0``)
    with the rules of :class:`Contact`; the set is a sequence of
    :class:`Contact` (indexing and iteration build them), accepted by
    :func:`validate_contacts` and so by every statics entry point that takes a
    contact list. :meth:`wrench_matrix` computes the generators from the
    arrays directly.

    Parameters
    ----------
    points : array_like, shape (n, 2) or (n, 3)
    normals : array_like, same shape
        Unit normals along which the contacts push on the body (checked, not normalised).
    mu : float or array_like, shape (n,)
        Friction coefficients, one for all or one each.
    model : ContactModel or str
        One model for the whole set (default ``"coulomb"``).
    torsion : float or array_like, shape (n,)
        Soft-finger torsion coefficients (``model="soft_finger"`` only).

    Examples
    --------
    >>> import numpy as np
    >>> s = ContactSet([[1, 0], [-1, 0]], [[-1, 0], [1, 0]], mu=0.5)
    >>> len(s), s.dim, s[1].point
    (2, 2, array([-1.,  0.]))
    >>> ContactSet.from_contacts(s.to_contacts()) == s
    True
    """

    points: FloatArray
    normals: FloatArray
    mu: FloatArray
    model: ContactModel
    torsion: FloatArray

    def __init__(
        self,
        points: ArrayLike,
        normals: ArrayLike,
        mu: float | ArrayLike = 0.0,
        model: ContactModel | str = ContactModel.COULOMB,
        torsion: float | ArrayLike = 0.0,
    ) -> None:
        p = as_finite_array(points, name="points")
        if p.ndim != 2 or p.shape[1] not in (2, 3):
            raise ShapeError(
                f"Expected points as an array of shape (n, 2) or (n, 3), got {p.shape}"
            )
        nrm = as_unit_vector_stack(normals, p.shape[1], name="normals")
        if nrm.shape != p.shape:
            raise ShapeError(
                f"Expected normals of the points' shape {p.shape}, got an array of shape "
                f"{nrm.shape}"
            )
        mus = _friction_array(mu, p.shape[0], "mu")
        tor = _friction_array(torsion, p.shape[0], "torsion")
        try:
            kind = ContactModel(model)
        except ValueError:
            options = ", ".join(repr(m.value) for m in ContactModel)
            raise ValidationError(f"Expected model to be one of {options}, got {model!r}") from None
        if kind is ContactModel.FRICTIONLESS and np.any(mus != 0.0):
            raise ValidationError("Expected mu = 0 for frictionless contacts")
        if kind is ContactModel.SOFT_FINGER and p.shape[1] == 2:
            raise ValidationError("Expected spatial points for soft-finger contacts")
        if kind is not ContactModel.SOFT_FINGER and np.any(tor != 0.0):
            raise ValidationError("Expected torsion = 0 unless model='soft_finger'")
        for name, value in (("points", p), ("normals", nrm), ("mu", mus), ("torsion", tor)):
            value.setflags(write=False)
            object.__setattr__(self, name, value)
        object.__setattr__(self, "model", kind)

    @classmethod
    def from_contacts(cls, contacts: Sequence[Contact]) -> ContactSet:
        """The set of a non-empty list of contacts of one dimension and one model.

        Examples
        --------
        >>> ContactSet.from_contacts([Contact([0, 0, 0], [0, 0, 1], mu=0.2)]).mu
        array([0.2])
        """
        items = validate_contacts(contacts)
        models = {c.model for c in items}
        if len(models) != 1:
            raise ValidationError("Expected contacts of one model, got a mixture")
        return cls(
            np.array([c.point for c in items]),
            np.array([c.normal for c in items]),
            np.array([c.mu for c in items]),
            models.pop(),
            np.array([c.torsion for c in items]),
        )

    @property
    def dim(self) -> int:
        """2 for planar contacts, 3 for spatial ones."""
        return int(self.points.shape[1])

    def __len__(self) -> int:
        return int(self.points.shape[0])

    def _item(self, i: int) -> Contact:
        # the arrays were checked as a whole when the set was built: no second check per item
        c = object.__new__(Contact)
        for name, value in (
            ("point", frozen_copy(self.points[i])),
            ("normal", frozen_copy(self.normals[i])),
            ("mu", float(self.mu[i])),
            ("model", self.model),
            ("torsion", float(self.torsion[i])),
            ("_cache", {}),
        ):
            object.__setattr__(c, name, value)
        return c

    @overload
    def __getitem__(self, index: int) -> Contact: ...

    @overload
    def __getitem__(self, index: slice) -> ContactSet: ...

    def __getitem__(self, index: int | slice) -> Contact | ContactSet:
        """The ``i``-th :class:`Contact`, or a :class:`ContactSet` of a slice."""
        if isinstance(index, slice):
            sl = slice(*index.indices(len(self)))
            return ContactSet(
                self.points[sl], self.normals[sl], self.mu[sl], self.model, self.torsion[sl]
            )
        return self._item(int(np.arange(len(self))[index]))

    def to_contacts(self) -> list[Contact]:
        """The contacts as a list of :class:`Contact`.

        Examples
        --------
        >>> ContactSet([[0, 0]], [[0, 1]]).to_contacts()[0].normal
        array([0., 1.])
        """
        return [self._item(i) for i in range(len(self))]

    def wrench_matrix(
        self, *, edges: int = PYRAMID_EDGES, inscribed: bool = True
    ) -> tuple[FloatArray, IntArray]:
        """The generators of all contacts as columns, with owners (as :func:`wrench_matrix`).

        Examples
        --------
        >>> W, owner = ContactSet([[1, 0], [-1, 0]], [[-1, 0], [1, 0]]).wrench_matrix()
        >>> W.shape, owner.tolist()
        ((3, 2), [0, 1])
        """
        as_edge_count(edges)
        if self.model is ContactModel.SOFT_FINGER or len(self) == 0:
            return wrench_matrix(self.to_contacts(), edges=edges, inscribed=inscribed)
        mu = self.mu if self.model is not ContactModel.FRICTIONLESS else 0.0 * self.mu
        return _array_generators(self.points, self.normals, mu, int(edges), bool(inscribed))
