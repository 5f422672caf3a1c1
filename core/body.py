"""The one rigid-body type of mechmanip, planar or spatial.

A :class:`RigidBody` holds what every engine asks of a body: its mass, its
inertia about the centre of mass, its shape (:mod:`mechmanip.geometry`), the
contact features derived from the shape (candidate points, a surface offset,
flat faces), a surface friction coefficient, and, for the quasi-static and
mode analyses, the contacts it has with fixed surroundings.

Frames
------
The *body frame* is the frame the shape is given in. ``com`` is the centre of
mass in that frame (by default the shape's centroid); ``contacts`` are
expressed in that frame too. The simulator works relative to the centre of
mass: :attr:`RigidBody.points` and :meth:`RigidBody.faces` are shifted so that
the centre of mass is the origin.

Examples
--------
>>> from mechmanip.geometry import Polygon
>>> b = RigidBody.from_shape(Polygon.rectangle(2.0, 1.0), mass=12.0, mu=0.3)
>>> b.dim, b.mass, float(b.inertia[0, 0]), b.points.shape
(2, 12.0, 5.0, (4, 2))
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.contact import Contact
from mechmanip.errors import ShapeError, ValidationError
from mechmanip.geometry import Box, Disc, Faces, PointSet, Polygon, Shape, Sphere
from mechmanip.tolerances import SYMMETRY_RTOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_friction, as_positive, as_vector, frozen_copy

__all__ = ["RigidBody"]

_SHAPES = (Polygon, Disc, Box, Sphere, PointSet)


@dataclass(frozen=True, slots=True, eq=False, init=False)
class RigidBody(ArrayValue):
    """A rigid body: mass, inertia about the centre of mass, shape, friction, contacts.

    Parameters
    ----------
    mass : float
        Positive.
    inertia : float or array_like
        Planar: the moment about the centre of mass (a positive number, stored
        as a (1, 1) array). Spatial: the symmetric positive-definite (3, 3)
        matrix about the centre of mass, in body axes.
    shape : Polygon, Disc, Box, Sphere or PointSet, optional
        The body's geometry in the body frame. Without one, the body is a
        point mass at ``com`` for contact purposes.
    com : array_like, optional
        Centre of mass in the body frame (default: the shape's centroid, or
        the origin without a shape).
    mu : float
        Surface friction coefficient (two bodies touch with the geometric mean).
    contacts : sequence of Contact
        Contacts with fixed surroundings, in the body frame (mode analysis,
        tray tilting, statics).
    name : str

    Raises
    ------
    ValidationError
        Non-positive mass or inertia, a non-symmetric spatial inertia, or
        shape, contacts and ``com`` of different dimensions.

    Examples
    --------
    >>> from mechmanip.contact import Contact
    >>> rod = RigidBody(1.0, 1.0 / 3.0, contacts=[Contact([0, -1], [0, 1], mu=0.5)])
    >>> rod.dim, rod.com, rod.contacts[0].mu
    (2, array([0., 0.]), 0.5)
    """

    mass: float
    inertia: FloatArray
    shape: Shape | None
    com: FloatArray
    mu: float
    contacts: tuple[Contact, ...]
    name: str

    def __init__(
        self,
        mass: float,
        inertia: float | ArrayLike,
        shape: Shape | None = None,
        *,
        com: ArrayLike | None = None,
        mu: float = 0.0,
        contacts: Sequence[Contact] = (),
        name: str = "",
    ) -> None:
        m = as_positive(mass, name="mass")
        if shape is not None and not isinstance(shape, _SHAPES):
            raise ValidationError(
                f"Expected a shape from mechmanip.geometry, got {type(shape).__name__}"
            )
        if isinstance(contacts, Contact) or not isinstance(contacts, Sequence):
            raise ValidationError("Expected contacts as a sequence of Contact")
        contacts = tuple(contacts)
        for c in contacts:
            if not isinstance(c, Contact):
                raise ValidationError(f"Expected Contact objects, got {type(c).__name__}")
        inertia_arr = np.atleast_2d(as_finite_array(inertia, name="inertia"))
        dim = 2 if inertia_arr.shape == (1, 1) else 3
        if inertia_arr.shape not in ((1, 1), (3, 3)):
            raise ValidationError(
                f"Expected a planar inertia (a number) or a (3, 3) matrix, got {inertia_arr.shape}"
            )
        if dim == 3:
            scale = float(np.abs(inertia_arr).max())
            if float(np.abs(inertia_arr - inertia_arr.T).max()) > SYMMETRY_RTOL * scale:
                raise ValidationError("Expected a symmetric inertia matrix")
        if float(np.linalg.eigvalsh(0.5 * (inertia_arr + inertia_arr.T)).min()) <= 0.0:
            raise ValidationError("Expected a positive-definite inertia")
        if shape is not None and shape.dim != dim:
            raise ShapeError(f"A {dim}-D inertia with a {shape.dim}-D shape")
        for c in contacts:
            if c.dim != dim:
                raise ShapeError(f"A {dim}-D body with a {c.dim}-D contact")
        if com is None:
            center = np.zeros(dim) if shape is None else np.asarray(shape.centroid, dtype=float)
        else:
            center = as_vector(com, dim, name="com")
        if not isinstance(name, str):
            raise ValidationError(f"Expected a string name, got {type(name).__name__}")
        object.__setattr__(self, "mass", m)
        object.__setattr__(self, "inertia", frozen_copy(inertia_arr))
        object.__setattr__(self, "shape", shape)
        object.__setattr__(self, "com", frozen_copy(np.array(center, dtype=np.float64)))
        object.__setattr__(self, "mu", as_friction(mu))
        object.__setattr__(self, "contacts", contacts)
        object.__setattr__(self, "name", name)

    # ------------------------------------------------------------------ builders

    @classmethod
    def from_shape(
        cls,
        shape: Shape,
        *,
        mass: float | None = None,
        density: float | None = None,
        mu: float = 0.0,
        contacts: Sequence[Contact] = (),
        name: str = "",
    ) -> RigidBody:
        """A uniform body of the given shape: inertia from the shape, centre of mass its centroid.

        Give ``mass`` or ``density`` (mass = density x area or volume), not both.

        Examples
        --------
        >>> from mechmanip.geometry import Box
        >>> RigidBody.from_shape(Box([1.0, 1.0, 1.0]), density=6.0).inertia.diagonal()
        array([1., 1., 1.])
        """
        if not isinstance(shape, Polygon | Disc | Box | Sphere):
            raise ValidationError(
                f"Expected a Polygon, Disc, Box or Sphere, got {type(shape).__name__} "
                "(a point set has no mass distribution; give the inertia to RigidBody)"
            )
        if (mass is None) == (density is None):
            raise ValidationError("Give exactly one of mass and density")
        m = (
            as_positive(mass, name="mass")
            if mass is not None
            else as_positive(density, name="density") * shape.measure  # type: ignore[arg-type]
        )
        return cls(m, shape.inertia(m), shape, mu=mu, contacts=contacts, name=name)

    @classmethod
    def planar_box(
        cls, width: float, height: float, mass: float = 1.0, *, mu: float = 0.0
    ) -> RigidBody:
        """A uniform ``width x height`` rectangle centred on its centre of mass.

        Examples
        --------
        >>> float(RigidBody.planar_box(1.0, 1.0, mass=6.0).inertia[0, 0])
        1.0
        """
        return cls.from_shape(Polygon.rectangle(width, height), mass=mass, mu=mu)

    @classmethod
    def polygon(cls, vertices: ArrayLike, mass: float = 1.0, *, mu: float = 0.0) -> RigidBody:
        """A uniform polygon (vertices in the body frame; the centre of mass is its centroid).

        Examples
        --------
        >>> b = RigidBody.polygon([[0, 0], [3, 0], [0, 3]], mass=2.0)
        >>> b.com
        array([1., 1.])
        """
        return cls.from_shape(Polygon(vertices), mass=mass, mu=mu)

    @classmethod
    def disc(cls, radius: float, mass: float = 1.0, *, mu: float = 0.0) -> RigidBody:
        """A uniform disc.

        Examples
        --------
        >>> RigidBody.disc(0.5, mass=2.0).radius
        0.5
        """
        return cls.from_shape(Disc(radius), mass=mass, mu=mu)

    @classmethod
    def box(cls, size: ArrayLike, mass: float = 1.0, *, mu: float = 0.0) -> RigidBody:
        """A uniform box with side lengths ``size``.

        Examples
        --------
        >>> RigidBody.box([1.0, 1.0, 1.0], mass=6.0).inertia.diagonal()
        array([1., 1., 1.])
        """
        return cls.from_shape(Box(size), mass=mass, mu=mu)

    @classmethod
    def sphere(cls, radius: float, mass: float = 1.0, *, mu: float = 0.0) -> RigidBody:
        """A uniform ball.

        Examples
        --------
        >>> RigidBody.sphere(1.0, mass=5.0).inertia.diagonal()
        array([2., 2., 2.])
        """
        return cls.from_shape(Sphere(radius), mass=mass, mu=mu)

    # ---------------------------------------------------------------- properties

    @property
    def dim(self) -> int:
        """2 (planar) or 3 (spatial)."""
        return 2 if self.inertia.shape == (1, 1) else 3

    @property
    def moment(self) -> float:
        """The planar moment of inertia about the centre of mass (planar bodies only).

        Examples
        --------
        >>> RigidBody(2.0, 0.5).moment
        0.5
        """
        if self.dim != 2:
            raise ValidationError("moment is the planar inertia; use .inertia for a spatial body")
        return float(self.inertia[0, 0])

    @property
    def radius_of_gyration(self) -> float:
        """``sqrt(I / m)`` (planar) or ``sqrt(trace(I) / 3m)`` (spatial)."""
        if self.dim == 2:
            return math.sqrt(self.moment / self.mass)
        return math.sqrt(float(np.trace(self.inertia)) / (3.0 * self.mass))

    @property
    def points(self) -> FloatArray:
        """Contact candidate points relative to the centre of mass, shape (k, d).

        A body without a shape has one point, its centre of mass.
        """
        if self.shape is None:
            return np.zeros((1, self.dim))
        pts = np.asarray(self.shape.contact_points, dtype=np.float64) - self.com
        pts.setflags(write=False)
        return pts

    @property
    def radius(self) -> float:
        """The surface's offset beyond each contact point (discs, spheres; 0 otherwise)."""
        return 0.0 if self.shape is None else float(self.shape.radius)

    def faces(self) -> Faces:
        """Flat faces relative to the centre of mass (other bodies' points touch these).

        Examples
        --------
        >>> RigidBody.planar_box(2.0, 2.0).faces().count
        4
        """
        if self.shape is None:
            return Faces.empty(self.dim)
        f = self.shape.faces()
        offset = f.offset - f.normal @ self.com
        shift = np.einsum("fd,d->f", f.tangent, self.com)[:, None]
        if self.dim == 3:
            t2 = np.cross(f.normal, f.tangent)
            shift = np.stack([f.tangent @ self.com, t2 @ self.com], axis=1)
        return Faces(f.normal, offset, f.tangent, f.lower - shift, f.upper - shift)

    def mass_matrix(self) -> FloatArray:
        """Planar: ``D = X^T diag(m, m, I) X`` for twists about the body-frame origin.

        ``D a`` is the wrench (about the body-frame origin) that gives a body at
        rest the acceleration twist ``a`` (about the same origin); spatial: the
        6 x 6 block matrix ``diag(I, m 1)`` about the centre of mass, in
        ``(omega, v)`` order.

        Examples
        --------
        >>> RigidBody(1.0, 1.0, com=[1.0, 0.0]).mass_matrix()
        array([[1., 0., 0.],
               [0., 1., 1.],
               [0., 1., 2.]])
        """
        if self.dim == 2:
            c = self.com
            x = np.array([[1.0, 0.0, -c[1]], [0.0, 1.0, c[0]], [0.0, 0.0, 1.0]])
            return np.asarray(x.T @ np.diag([self.mass, self.mass, self.moment]) @ x)
        out = np.zeros((6, 6))
        out[:3, :3] = self.inertia
        out[3:, 3:] = self.mass * np.eye(3)
        return out

    def with_contacts(self, contacts: Sequence[Contact]) -> RigidBody:
        """The same body with other contacts (body frame).

        Examples
        --------
        >>> from mechmanip.contact import Contact
        >>> len(RigidBody(1.0, 1.0).with_contacts([Contact([0, 0], [0, 1])]).contacts)
        1
        """
        return RigidBody(
            self.mass, self.inertia, self.shape, com=self.com, mu=self.mu,
            contacts=contacts, name=self.name,
        )  # fmt: skip
