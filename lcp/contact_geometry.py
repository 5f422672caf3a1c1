"""Fixed geometry and contact frames of the time stepper (Mason 2001, section 8.6).

* :class:`HalfSpace`: fixed geometry ``{x : n . x >= c}`` with friction and
  restitution; the gap of a body point ``p`` with surface offset ``r`` is
  ``n . p - c - r``.
* :func:`contact_frame`: at a contact normal ``n``, the tangent basis (planar
  ``(-ny, nx)``; spatial ``t1, t2 = n x t1``) and the edges of the linearised
  friction cone (planar: the two exact edges ``+-t``; spatial: ``edges``
  directions evenly spaced from ``t1``).
* :data:`Body`: the old simulator body type, kept for one release as a
  deprecated callable that returns the equivalent :class:`mechmanip.RigidBody`.

Examples
--------
>>> import numpy as np
>>> frame = contact_frame(np.array([0.0, 1.0]), 2)
>>> frame.basis, frame.pyramid + 0.0
(array([[-1.,  0.]]), array([[-1.,  0.],
       [ 1.,  0.]]))
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.body import RigidBody
from mechmanip.errors import ValidationError
from mechmanip.geometry import Faces, PointSet
from mechmanip.tolerances import UNIT_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import (
    as_finite_array,
    as_friction,
    as_positive,
    as_unit_vector,
    frozen_copy,
)

__all__ = ["Body", "ContactFrame", "HalfSpace", "contact_frame", "cross3"]


@dataclass(frozen=True, slots=True, eq=False, init=False)
class HalfSpace(ArrayValue):
    """Fixed geometry ``{x : n . x >= offset}`` with friction ``mu`` and restitution.

    Examples
    --------
    >>> HalfSpace([0.0, 1.0], 0.0, mu=0.5).normal
    array([0., 1.])
    """

    normal: FloatArray
    offset: float
    mu: float
    restitution: float

    def __init__(
        self, normal: ArrayLike, offset: float = 0.0, mu: float = 0.0, restitution: float = 0.0
    ) -> None:
        n = np.asarray(normal, dtype=np.float64)
        object.__setattr__(
            self,
            "normal",
            frozen_copy(as_unit_vector(n, n.shape[0] if n.ndim == 1 else 3, name="normal")),
        )
        if self.normal.shape[0] not in (2, 3):
            raise ValidationError("Expected a planar (2,) or spatial (3,) half-space normal")
        off = float(offset)
        if not math.isfinite(off):
            raise ValidationError(f"Expected a finite offset, got {offset!r}")
        object.__setattr__(self, "offset", off)
        object.__setattr__(self, "mu", as_friction(mu))
        e = float(restitution)
        if not 0.0 <= e <= 1.0:
            raise ValidationError(f"Expected restitution in [0, 1], got {restitution!r}")
        object.__setattr__(self, "restitution", e)


def cross3(a: FloatArray, b: FloatArray) -> FloatArray:
    """``a x b`` for 3-vectors or broadcast rows of 3-vectors (``numpy.cross`` is slow on tiny
    inputs, and this is the simulator's inner loop).

    Examples
    --------
    >>> cross3(np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0]))
    array([0., 0., 1.])
    """
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    out[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    out[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


@dataclass(frozen=True, slots=True, eq=False)
class ContactFrame(ArrayValue):
    """The directions of one contact normal: normal, tangent basis, friction-pyramid edges.

    Attributes
    ----------
    normal : numpy.ndarray, shape (d,)
    basis : numpy.ndarray, shape (d - 1, d)
        Planar ``(-ny, nx)``; spatial ``t1`` and ``t2 = n x t1``.
    pyramid : numpy.ndarray, shape (k, d)
        Unit edges of the linearised friction cone, in the tangent plane.
    stacked : numpy.ndarray, shape (1 + (d - 1) + k, d)
        ``normal``, ``basis`` and ``pyramid`` as rows, so that one Jacobian
        evaluation gives all three row blocks of a contact.

    Examples
    --------
    >>> contact_frame(np.array([0.0, 0.0, 1.0]), 4).stacked.shape
    (7, 3)
    """

    normal: FloatArray
    basis: FloatArray
    pyramid: FloatArray
    stacked: FloatArray

    def __post_init__(self) -> None:
        self._freeze_arrays()


def _tangents(n: FloatArray, edges: int) -> FloatArray:
    if n.shape[0] == 2:
        t = np.array([-n[1], n[0]])
        return np.vstack((t, -t)) if edges else t[None, :]
    axis = np.zeros(3)
    axis[int(np.argmin(np.abs(n)))] = 1.0
    t1 = cross3(axis, n)
    t1 /= math.sqrt(float(t1 @ t1))
    t2 = cross3(n, t1)
    if edges == 0:
        return np.vstack((t1, t2))
    a = 2.0 * np.pi * np.arange(edges) / edges
    return np.asarray(np.cos(a)[:, None] * t1 + np.sin(a)[:, None] * t2)


def contact_frame(normal: FloatArray, edges: int) -> ContactFrame:
    """The tangent basis and the friction-pyramid edges at a unit contact normal.

    Parameters
    ----------
    normal : numpy.ndarray, shape (2,) or (3,)
        Unit normal (not re-validated: the inner loop passes checked normals).
    edges : int
        Pyramid edges for a spatial normal (planar pyramids have the two exact
        edges ``+-t`` whatever ``edges`` is, as long as it is positive).

    Returns
    -------
    ContactFrame

    Examples
    --------
    The spatial tangent ``t1`` is normal to ``n`` and to the axis along which
    ``n`` has its smallest component:

    >>> f = contact_frame(np.array([0.0, 0.0, 1.0]), 4)
    >>> f.basis.round(12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.]])
    >>> f.pyramid.shape
    (4, 3)
    """
    n = np.asarray(normal, dtype=np.float64)
    basis = _tangents(n, 0)
    pyramid = _tangents(n, 2 if n.shape[0] == 2 else edges)
    return ContactFrame(n, basis, pyramid, np.vstack((n[None, :], basis, pyramid)))


# -- the deprecated body type -----------------------------------------------------------------


def _faces_from_rows(rows: FloatArray, dim: int) -> Faces:
    """Packed face rows (width 5 planar, 11 spatial) as the model's :class:`Faces`."""
    if dim == 2:
        tangent = np.column_stack((-rows[:, 1], rows[:, 0]))
        return Faces(rows[:, :2], rows[:, 2], tangent, rows[:, 3:4], rows[:, 4:5])
    return Faces(rows[:, :3], rows[:, 3], rows[:, 4:7], rows[:, 7:11:2], rows[:, 8:11:2])


def _warn(name: str, new: str) -> None:
    warnings.warn(
        f"mechmanip.lcp.dynamics.{name} is deprecated; use mechmanip.{new} "
        "(the old name goes in the next release)",
        DeprecationWarning,
        stacklevel=3,
    )


class _DeprecatedBody:
    """Deprecated: the old simulator body; build a :class:`mechmanip.RigidBody` instead.

    ``Body(mass, inertia, points, radius=0.0, *, faces=None, mu=0.0)`` warns and
    returns ``RigidBody(mass, inertia, PointSet(points, radius, faces), com=0, mu=mu)``:
    ``points`` are relative to the centre of mass; ``faces`` are the old packed
    rows, planar ``(nx, ny, c, s_min, s_max)`` (range along ``(-ny, nx)``) or
    spatial ``(n, c, t1, a_min, a_max, b_min, b_max)`` (ranges along ``t1`` and
    ``t2 = n x t1``). ``Body.planar_box``, ``.box``, ``.disc`` and ``.sphere``
    warn and return the RigidBody builders' bodies.

    Examples
    --------
    >>> import warnings
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore", DeprecationWarning)
    ...     b = Body.planar_box(2.0, 1.0, mass=3.0)
    >>> type(b).__name__, b.points.shape
    ('RigidBody', (4, 2))
    """

    def __call__(
        self,
        mass: float,
        inertia: ArrayLike,
        points: ArrayLike,
        radius: float = 0.0,
        *,
        faces: ArrayLike | None = None,
        mu: float = 0.0,
    ) -> RigidBody:
        _warn("Body", "RigidBody(mass, inertia, PointSet(points, radius, faces), com=...)")
        pts = as_finite_array(points, name="points", shape=(None, None))
        if pts.shape[1] not in (2, 3) or pts.shape[0] == 0:
            raise ValidationError(f"Expected points of shape (k, 2) or (k, 3), got {pts.shape}")
        dim = pts.shape[1]
        inertia_arr = np.atleast_2d(np.asarray(inertia, dtype=np.float64))
        expected = (1, 1) if dim == 2 else (3, 3)
        if inertia_arr.shape != expected:
            raise ValidationError(f"Expected inertia of shape {expected}, got {inertia_arr.shape}")
        width = 5 if dim == 2 else 11
        rows = (
            np.zeros((0, width))
            if faces is None
            else as_finite_array(faces, name="faces", shape=(None, width))
        )
        if rows.shape[0]:
            if np.any(np.abs(np.linalg.norm(rows[:, :dim], axis=1) - 1.0) > UNIT_ATOL):
                raise ValidationError("Expected unit face normals")
            if dim == 3:
                t1 = rows[:, 4:7]
                if np.any(np.abs(np.linalg.norm(t1, axis=1) - 1.0) > UNIT_ATOL) or np.any(
                    np.abs(np.einsum("ij,ij->i", t1, rows[:, :3])) > UNIT_ATOL
                ):
                    raise ValidationError("Expected face tangents t1 of unit length, normal to n")
        shape = PointSet(
            pts, as_positive(radius, name="radius", allow_zero=True), _faces_from_rows(rows, dim)
        )
        return RigidBody(mass, inertia_arr, shape, com=np.zeros(dim), mu=mu)

    def planar_box(
        self, width: float, height: float, mass: float = 1.0, *, mu: float = 0.0
    ) -> RigidBody:
        """Deprecated: :meth:`mechmanip.RigidBody.planar_box`."""
        _warn("Body.planar_box", "RigidBody.planar_box")
        return RigidBody.planar_box(width, height, mass, mu=mu)

    def disc(self, radius: float, mass: float = 1.0) -> RigidBody:
        """Deprecated: :meth:`mechmanip.RigidBody.disc`."""
        _warn("Body.disc", "RigidBody.disc")
        return RigidBody.disc(radius, mass)

    def box(self, size: ArrayLike, mass: float = 1.0, *, mu: float = 0.0) -> RigidBody:
        """Deprecated: :meth:`mechmanip.RigidBody.box`."""
        _warn("Body.box", "RigidBody.box")
        return RigidBody.box(size, mass, mu=mu)

    def sphere(self, radius: float, mass: float = 1.0) -> RigidBody:
        """Deprecated: :meth:`mechmanip.RigidBody.sphere`."""
        _warn("Body.sphere", "RigidBody.sphere")
        return RigidBody.sphere(radius, mass)


#: Deprecated alias of the old simulator body type: calling it warns and returns the
#: equivalent :class:`mechmanip.RigidBody` (removed in the next release).
Body = _DeprecatedBody()
