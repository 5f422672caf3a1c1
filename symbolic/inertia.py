"""Mass properties by symbolic integration: angular inertia matrices of rigid bodies.

Mason 2001, section 8.6. The angular inertia matrix about the origin of a body
of density ``rho`` occupying a region ``V`` is (eq. 8.63-8.70)

.. math:: I = \\int_V \\rho\\,(|x|^2 I_3 - x x^T)\\, dV ,

the parallel axis theorem moves it from the centre of mass to a point ``p``
(theorem 8.3, eq. 8.80): ``I_p = I + M(|p|^2 I_3 - p p^T)``; the scalar inertia
about a direction ``n`` is ``n^T I n = M k_n^2`` with ``k_n`` the radius of
gyration (eq. 8.74-8.75); the inertia ellipsoid is ``r^T I r = a`` (eq. 8.76).

Results are :class:`MassProperties` values holding SymPy expressions (mass,
centre of mass, inertia about the centre of mass, in one frame), so symbolic
dimensions stay symbolic. :class:`MassProperties` is the exact counterpart of
the mass, centre of mass and inertia of the one body type,
:class:`mechmanip.RigidBody`, not a second body type: it has no contacts or
friction, and :meth:`MassProperties.to_body` gives the numeric body. The
model's shapes (:class:`mechmanip.geometry.Polygon`, ``Disc``, ``Box``,
``Sphere``) are integrated exactly by
:func:`mechmanip.symbolic.shape_inertia.shape_mass_properties`.

Examples
--------
>>> import sympy as sp
>>> from mechmanip.symbolic.inertia import cylinder
>>> c = cylinder(1, 1)
>>> c.mass, c.inertia.diagonal()
(pi, Matrix([[pi/3, pi/3, pi/2]]))
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
import sympy as sp

from mechmanip.errors import ShapeError, ValidationError
from mechmanip.symbolic._checks import column_vector
from mechmanip.symbolic.compile import as_symbols
from mechmanip.tolerances import GEOMETRY_ATOL, RATIONAL_RTOL

if TYPE_CHECKING:
    from mechmanip.body import RigidBody
    from mechmanip.contact import Contact
    from mechmanip.geometry import Shape

__all__ = [
    "MassProperties",
    "PrincipalAxes",
    "box",
    "check_inertia",
    "composite",
    "cone",
    "cylinder",
    "inertia_ellipsoid_axes",
    "integrate_mass_properties",
    "kinetic_energy",
    "parallel_axis",
    "polygonal_prism",
    "principal_axes",
    "radius_of_gyration",
    "sphere",
]


def _vec3(v: Any, name: str) -> sp.ImmutableMatrix:
    return column_vector(v, 3, name)


def _mat3(m: Any, name: str) -> sp.ImmutableMatrix:
    try:
        out = sp.ImmutableMatrix(m)
    except (TypeError, ValueError, sp.SympifyError) as exc:
        raise ShapeError(f"Expected {name} as a 3 x 3 matrix, got {m!r}") from exc
    if out.shape != (3, 3):
        raise ShapeError(f"Expected {name} as a matrix of shape (3, 3), got shape {out.shape}")
    return out


def _tidy(e: sp.Expr) -> sp.Expr:
    """Cheap canonical form for integration results (no ``simplify``)."""
    return sp.factor(sp.cancel(e))


def _point_mass_inertia(p: sp.ImmutableMatrix) -> sp.ImmutableMatrix:
    return sp.ImmutableMatrix((p.T * p)[0] * sp.eye(3) - p * p.T)


def check_inertia(inertia: Any, *, atol: float = GEOMETRY_ATOL) -> sp.ImmutableMatrix:
    """Validate an angular inertia matrix: 3 x 3, symmetric, and physical when numeric.

    Numeric matrices must have non-negative principal moments satisfying the
    triangle inequalities ``I1 + I2 >= I3`` (every real body does).

    Parameters
    ----------
    inertia : sympy or array-like, shape (3, 3)
        The matrix.
    atol : float
        Absolute slack of the numeric checks. Default
        :data:`mechmanip.tolerances.GEOMETRY_ATOL`.

    Returns
    -------
    sympy.ImmutableMatrix

    Raises
    ------
    ShapeError
        If it is not 3 x 3.
    ValidationError
        If it is not symmetric, or numeric and not a physical inertia.

    Notes
    -----
    Floating-point matrices are accepted when symmetric to ``atol`` (relative
    to their largest entry) and returned symmetrised.

    Examples
    --------
    >>> check_inertia([[1, 0, 0], [0, 2, 0], [0, 0, 2]]).diagonal()
    Matrix([[1, 2, 2]])
    >>> check_inertia([[1, 0, 0], [0, 1, 0], [0, 0, 3]])
    Traceback (most recent call last):
    ...
    mechmanip.errors.ValidationError: Expected principal moments satisfying the triangle ...
    """
    m = _mat3(inertia, "inertia")
    exact = m.free_symbols or not m.has(sp.Float)
    if exact and (m - m.T).applyfunc(sp.expand) != sp.zeros(3, 3):
        raise ValidationError(f"Expected a symmetric inertia matrix, got {m.tolist()}")
    if not m.free_symbols:
        a = np.array(m.evalf(), dtype=np.float64)
        if not np.all(np.isfinite(a)):
            raise ValidationError("Expected a finite inertia matrix")
        if np.abs(a - a.T).max() > atol * max(1.0, float(np.abs(a).max())):
            raise ValidationError(f"Expected a symmetric inertia matrix, got {a.tolist()}")
        if m.has(sp.Float):
            m = sp.ImmutableMatrix((m + m.T) / 2)
        w = np.linalg.eigvalsh(a)
        scale = max(1.0, float(np.abs(w).max()))
        if w[0] < -atol * scale:
            raise ValidationError(f"Expected non-negative principal moments, got {w.tolist()}")
        if w[0] + w[1] < w[2] - atol * scale:
            raise ValidationError(
                f"Expected principal moments satisfying the triangle inequality, got {w.tolist()}"
            )
    return m


@dataclass(frozen=True, slots=True)
class MassProperties:
    """The exact result of a mass-property derivation: mass, centre of mass, inertia.

    The exact counterpart of the ``mass``, ``com`` and ``inertia`` of the one
    body type, :class:`mechmanip.RigidBody` (not a second body type: no
    contacts, friction or faces); :meth:`to_body` gives the numeric body.

    Attributes
    ----------
    mass : sympy.Expr
        Total mass M.
    center : sympy.ImmutableMatrix, shape (3, 1)
        Centre of mass in the body's reference frame.
    inertia : sympy.ImmutableMatrix, shape (3, 3)
        Angular inertia about the centre of mass, in the same frame's axes.
    shape : mechmanip.geometry shape or None
        The model shape the properties were integrated over
        (:func:`mechmanip.symbolic.shape_inertia.shape_mass_properties`), or
        None for other regions. A planar shape (Polygon, Disc) is a lamina in
        the plane ``z = 0``: its planar moment is ``inertia[2, 2]``.

    Examples
    --------
    >>> b = box(2, 2, 2)
    >>> b.mass, b.inertia.diagonal()
    (8, Matrix([[16/3, 16/3, 16/3]]))
    """

    mass: sp.Expr
    center: sp.ImmutableMatrix
    inertia: sp.ImmutableMatrix
    shape: Shape | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "mass", sp.sympify(self.mass))
        object.__setattr__(self, "center", _vec3(self.center, "center"))
        object.__setattr__(self, "inertia", check_inertia(self.inertia))
        if self.mass.is_number and not self.mass.is_positive:
            raise ValidationError(f"Expected a positive mass, got {self.mass}")

    def inertia_about(self, point: Any) -> sp.ImmutableMatrix:
        """Angular inertia about ``point`` by the parallel axis theorem (eq. 8.80).

        Examples
        --------
        >>> box(1, 1, 1).inertia_about([0, 0, 1]).diagonal()
        Matrix([[7/6, 7/6, 1/6]])
        """
        p = _vec3(point, "point") - self.center
        return parallel_axis(self.inertia, self.mass, p)

    def to_body(
        self, *, mu: float = 0.0, contacts: Sequence[Contact] = (), name: str = ""
    ) -> RigidBody:
        """The numeric :class:`mechmanip.RigidBody` with these (evaluated) mass properties.

        A planar shape gives a planar body (moment ``inertia[2, 2]``, centre of
        mass ``center[:2]``); otherwise a spatial body with the 3 x 3 inertia.

        Raises
        ------
        ValidationError
            If an entry still has free symbols.

        Examples
        --------
        >>> from mechmanip.geometry import Disc
        >>> from mechmanip.symbolic.shape_inertia import shape_mass_properties
        >>> body = shape_mass_properties(Disc(1.0), density=2).to_body()
        >>> body.dim, round(body.mass, 12), round(body.moment, 12)
        (2, 6.28318530718, 3.14159265359)
        >>> box(1, 2, 3).to_body().inertia.diagonal().tolist()
        [6.5, 5.0, 2.5]
        """
        from mechmanip.body import RigidBody

        symbols = self.mass.free_symbols | self.center.free_symbols | self.inertia.free_symbols
        if symbols:
            names = sorted(str(x) for x in symbols)
            raise ValidationError(f"Expected numeric mass properties, got symbols {names}")
        mass = float(self.mass)
        center = np.array(self.center.evalf(), dtype=np.float64).ravel()
        inertia = np.array(self.inertia.evalf(), dtype=np.float64)
        if self.shape is not None and self.shape.dim == 2:
            return RigidBody(
                mass, inertia[2, 2], self.shape, com=center[:2], mu=mu, contacts=contacts, name=name
            )
        return RigidBody(mass, inertia, self.shape, com=center, mu=mu, contacts=contacts, name=name)

    def transformed(self, rotation: Any, translation: Any = (0, 0, 0)) -> MassProperties:
        """The same body moved by ``x -> R x + t``: centre ``R c + t``, inertia ``R I R^T`` (8.72).

        Examples
        --------
        >>> import sympy as sp
        >>> R = sp.Matrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]])
        >>> box(1, 2, 3).transformed(R, [1, 0, 0]).inertia.diagonal()
        Matrix([[5, 13/2, 5/2]])
        """
        R = _mat3(rotation, "rotation")
        t = _vec3(translation, "translation")
        return MassProperties(
            self.mass,
            sp.ImmutableMatrix(R * self.center + t),
            sp.ImmutableMatrix(R * self.inertia * R.T),
        )


def parallel_axis(inertia: Any, mass: Any, p: Any) -> sp.ImmutableMatrix:
    """Parallel axis theorem ``I_p = I + M(|p|^2 I_3 - p p^T)`` (Mason 2001, thm 8.3, eq. 8.80).

    Parameters
    ----------
    inertia : sympy matrix, shape (3, 3)
        Angular inertia about the centre of mass.
    mass : sympy expression
        Total mass M.
    p : sympy 3-vector
        The new reference point relative to the centre of mass.

    Returns
    -------
    sympy.ImmutableMatrix, shape (3, 3)

    Examples
    --------
    >>> import sympy as sp
    >>> parallel_axis(sp.zeros(3, 3), 2, [1, 0, 0])
    Matrix([
    [0, 0, 0],
    [0, 2, 0],
    [0, 0, 2]])
    """
    Ic = _mat3(inertia, "inertia")
    return sp.ImmutableMatrix(Ic + sp.sympify(mass) * _point_mass_inertia(_vec3(p, "p")))


def integrate_mass_properties(
    density: Any,
    coords: Sequence[Any],
    limits: Sequence[tuple[Any, Any]],
    *,
    position: Any = None,
    jacobian: Any = 1,
    simplify: bool = False,
) -> MassProperties:
    """Mass properties by symbolic integration over a region (Mason 2001, eq. 8.63-8.70).

    The region is the iterated integral ``int ... int f jacobian d coords[0] ...
    d coords[-1]``, innermost first: ``limits[k] = (lo, hi)`` for ``coords[k]``,
    and limits may depend on coordinates integrated later (outer ones).

    Parameters
    ----------
    density : sympy expression
        Density, possibly a function of the coordinates.
    coords : sequence of 3 sympy.Symbol
        Integration variables.
    limits : sequence of 3 (lo, hi)
        Their limits, innermost first.
    position : sympy 3-vector, optional
        Cartesian position as a function of ``coords`` (default: the coordinates
        themselves are x, y, z).
    jacobian : sympy expression
        Volume element factor (``r`` for cylindrical, ``r**2 sin(phi)`` for
        spherical coordinates).
    simplify : bool
        Apply ``sympy.simplify`` to the results (default False: results are
        put in a cheap canonical form with ``cancel`` and ``factor``).

    Returns
    -------
    MassProperties

    Raises
    ------
    ValidationError, ShapeError
        For bad coordinates or limits.

    Examples
    --------
    >>> import sympy as sp
    >>> r, t, z = sp.symbols("r t z")
    >>> pos = [r * sp.cos(t), r * sp.sin(t), z]
    >>> lim = [(0, 1), (0, 2 * sp.pi), (-sp.Rational(1, 2), sp.Rational(1, 2))]
    >>> body = integrate_mass_properties(1, [r, t, z], lim, position=pos, jacobian=r)
    >>> body.inertia.diagonal()
    Matrix([[pi/3, pi/3, pi/2]])
    """
    qs = as_symbols(coords, name="coords")
    if len(qs) != 3:
        raise ShapeError(f"Expected 3 integration coordinates, got {len(qs)}")
    if len(limits) != 3 or any(len(lim) != 2 for lim in limits):
        raise ShapeError("Expected limits as three (lo, hi) pairs, innermost first")
    x = _vec3(qs if position is None else position, "position")
    w = sp.sympify(density) * sp.sympify(jacobian)

    def integrate(f: sp.Expr) -> sp.Expr:
        out = f
        for s, (lo, hi) in zip(qs, limits, strict=True):
            out = sp.integrate(out, (s, lo, hi))
        return _tidy(out)

    mass = integrate(w)
    if mass == 0:
        raise ValidationError("Expected a region of non-zero mass")
    first = [integrate(w * xi) for xi in x]
    center = sp.ImmutableMatrix([_tidy(fi / mass) for fi in first])
    second = sp.zeros(3, 3)
    for i in range(3):
        for j in range(i, 3):
            second[i, j] = second[j, i] = integrate(w * x[i] * x[j])
    # inertia about the origin: trace(S) I - S, then move to the centre of mass
    origin = second.trace() * sp.eye(3) - second
    Ic = (origin - mass * _point_mass_inertia(center)).applyfunc(_tidy)
    if simplify:
        mass, center, Ic = (
            sp.simplify(mass),
            center.applyfunc(sp.simplify),
            Ic.applyfunc(sp.simplify),
        )
    return MassProperties(mass, center, sp.ImmutableMatrix(Ic))


def box(a: Any, b: Any, c: Any, *, density: Any = 1) -> MassProperties:
    """Uniform box of side lengths a, b, c along x, y, z, centred at the origin.

    Examples
    --------
    >>> import sympy as sp
    >>> a, b, c, m = sp.symbols("a b c m", positive=True)
    >>> sp.simplify(box(a, b, c).inertia[0, 0] / box(a, b, c).mass)
    b**2/12 + c**2/12
    """
    x, y, z = sp.symbols("x y z", real=True)
    a, b, c = sp.sympify(a), sp.sympify(b), sp.sympify(c)
    lim = [(-a / 2, a / 2), (-b / 2, b / 2), (-c / 2, c / 2)]
    return integrate_mass_properties(density, [x, y, z], lim)


def cylinder(radius: Any, height: Any, *, density: Any = 1) -> MassProperties:
    """Uniform solid cylinder, axis z, centred at its centre of mass (Mason 2001, eq. 8.81-8.95).

    Examples
    --------
    >>> cylinder(1, 1).inertia.diagonal()
    Matrix([[pi/3, pi/3, pi/2]])
    """
    r, t, z = sp.symbols("r t z", real=True)
    R, h = sp.sympify(radius), sp.sympify(height)
    return integrate_mass_properties(
        density,
        [r, t, z],
        [(0, R), (0, 2 * sp.pi), (-h / 2, h / 2)],
        position=[r * sp.cos(t), r * sp.sin(t), z],
        jacobian=r,
    )


def sphere(radius: Any, *, density: Any = 1) -> MassProperties:
    """Uniform solid sphere centred at the origin (``I = 2/5 M R^2``).

    Examples
    --------
    >>> s = sphere(1)
    >>> s.mass, s.inertia[0, 0]
    (4*pi/3, 8*pi/15)
    """
    r, ph, th = sp.symbols("r phi theta", real=True)
    R = sp.sympify(radius)
    pos = [r * sp.sin(ph) * sp.cos(th), r * sp.sin(ph) * sp.sin(th), r * sp.cos(ph)]
    return integrate_mass_properties(
        density,
        [r, ph, th],
        [(0, R), (0, sp.pi), (0, 2 * sp.pi)],
        position=pos,
        jacobian=r**2 * sp.sin(ph),
    )


def cone(radius: Any, height: Any, *, density: Any = 1) -> MassProperties:
    """Uniform solid right circular cone, base of given radius on z = 0, apex at z = height.

    The centre of mass is at ``z = h/4``; about it ``Izz = 3/10 M R^2`` and
    ``Ixx = 3/20 M R^2 + 3/80 M h^2``.

    Examples
    --------
    >>> c = cone(1, 1)
    >>> c.center.T, c.inertia.diagonal() / c.mass
    (Matrix([[0, 0, 1/4]]), Matrix([[3/16, 3/16, 3/10]]))
    """
    r, t, z = sp.symbols("r t z", real=True)
    R, h = sp.sympify(radius), sp.sympify(height)
    return integrate_mass_properties(
        density,
        [r, t, z],
        [(0, R * (1 - z / h)), (0, 2 * sp.pi), (0, h)],
        position=[r * sp.cos(t), r * sp.sin(t), z],
        jacobian=r,
    )


def polygonal_prism(vertices: Sequence[Any], height: Any, *, density: Any = 1) -> MassProperties:
    """Uniform prism over a simple polygon in the xy-plane, extruded over ``-h/2 <= z <= h/2``.

    The polygon is integrated as a fan of triangles from its first vertex, with
    signed areas, so it may be non-convex; vertices must be counter-clockwise
    (symbolic coordinates are allowed).

    Parameters
    ----------
    vertices : sequence of (x, y)
        Polygon vertices, counter-clockwise, at least three.
    height : sympy expression
        Extrusion height h.
    density : sympy expression
        Uniform density.

    Raises
    ------
    ShapeError
        If fewer than three 2-D vertices are given.
    ValidationError
        If the numeric signed area is not positive (clockwise or degenerate).

    Examples
    --------
    >>> p = polygonal_prism([(-1, -1), (1, -1), (1, 1), (-1, 1)], 2)
    >>> p.inertia == box(2, 2, 2).inertia
    True
    """
    pts = [tuple(sp.sympify(c) for c in v) for v in vertices]
    if len(pts) < 3 or any(len(v) != 2 for v in pts):
        raise ShapeError("Expected at least three (x, y) vertices")
    u, w, z = sp.symbols("u w z", real=True)
    h = sp.sympify(height)
    rho = sp.sympify(density)
    mass = sp.Integer(0)
    first = sp.zeros(3, 1)
    second = sp.zeros(3, 3)
    v0 = sp.Matrix(pts[0])
    for k in range(1, len(pts) - 1):
        e1, e2 = sp.Matrix(pts[k]) - v0, sp.Matrix(pts[k + 1]) - v0
        det = e1[0] * e2[1] - e1[1] * e2[0]
        xy = v0 + u * e1 + w * e2
        x = sp.Matrix([xy[0], xy[1], z])

        def tri(f: sp.Expr, det: sp.Expr = det) -> sp.Expr:
            g = sp.integrate(f * det * rho, (z, -h / 2, h / 2))
            g = sp.integrate(g, (u, 0, 1 - w))
            return sp.expand(sp.integrate(g, (w, 0, 1)))

        mass += tri(sp.Integer(1))
        for i in range(3):
            first[i] += tri(x[i])
            for j in range(i, 3):
                second[i, j] += tri(x[i] * x[j])
    for i in range(3):
        for j in range(i):
            second[i, j] = second[j, i]
    mass = sp.factor(mass)
    if mass.is_number and not mass.is_positive:
        raise ValidationError(
            f"Expected counter-clockwise vertices enclosing positive area, got mass {mass}"
        )
    center = sp.ImmutableMatrix((first / mass).applyfunc(_tidy))
    origin = second.trace() * sp.eye(3) - second
    Ic = (origin - mass * _point_mass_inertia(center)).applyfunc(_tidy)
    return MassProperties(mass, center, sp.ImmutableMatrix(Ic))


def composite(parts: Sequence[MassProperties]) -> MassProperties:
    """Mass properties of a body made of parts given in one common frame (Mason 2001, section 8.6).

    Mass adds, the centre of mass is the mass-weighted mean, and the inertia is
    the sum of each part's inertia moved to the common centre of mass (8.80).

    Examples
    --------
    >>> import sympy as sp
    >>> half = sp.Rational(1, 2)
    >>> left = box(1, 1, 1).transformed(sp.eye(3), [-half, 0, 0])
    >>> right = box(1, 1, 1).transformed(sp.eye(3), [half, 0, 0])
    >>> composite([left, right]).inertia == box(2, 1, 1).inertia
    True
    """
    if not parts:
        raise ValidationError("Expected at least one part")
    for i, p in enumerate(parts):
        if not isinstance(p, MassProperties):
            raise ValidationError(f"Expected parts[{i}] as MassProperties, got {type(p).__name__}")
    M = sp.Add(*[p.mass for p in parts])
    c = sp.Matrix.zeros(3, 1)
    for p in parts:
        c += p.mass * p.center
    c = (c / M).applyfunc(_tidy)
    Ic = sp.zeros(3, 3)
    for p in parts:
        Ic += p.inertia + p.mass * _point_mass_inertia(sp.ImmutableMatrix(p.center - c))
    return MassProperties(_tidy(M), sp.ImmutableMatrix(c), sp.ImmutableMatrix(Ic.applyfunc(_tidy)))


@dataclass(frozen=True, slots=True)
class PrincipalAxes:
    """Principal moments and axes: ``I = R diag(moments) R^T`` with R a rotation.

    Attributes
    ----------
    moments : tuple of sympy.Expr
        Principal moments, ascending when numeric.
    axes : sympy.ImmutableMatrix, shape (3, 3)
        Columns are the principal axes (a proper rotation).

    Examples
    --------
    >>> principal_axes(cylinder(1, 1).inertia).moments
    (pi/3, pi/3, pi/2)
    """

    moments: tuple[sp.Expr, sp.Expr, sp.Expr]
    axes: sp.ImmutableMatrix


def principal_axes(inertia: Any) -> PrincipalAxes:
    """Principal moments and axes of an inertia matrix (eigen-decomposition, eq. 8.71-8.72).

    A diagonal matrix (numeric or symbolic) gives its diagonal and the identity.
    A numeric matrix is diagonalised exactly by SymPy when its eigenvalues are
    rational, otherwise in floating point; its axes form a right-handed frame.

    Raises
    ------
    ValidationError
        If the matrix is symbolic and not diagonal (eigenvectors of a general
        symbolic matrix are not a useful closed form).

    Examples
    --------
    >>> principal_axes([[3, 1, 0], [1, 3, 0], [0, 0, 2]]).moments
    (2, 2, 4)
    """
    m = check_inertia(inertia)
    if m.is_diagonal():
        return PrincipalAxes((m[0, 0], m[1, 1], m[2, 2]), sp.ImmutableMatrix(sp.eye(3)))
    if m.free_symbols:
        raise ValidationError(
            "Expected a numeric or diagonal inertia for principal axes; "
            f"got a symbolic matrix in {sorted(str(s) for s in m.free_symbols)}"
        )
    a = np.array(m.evalf(), dtype=np.float64)
    w, V = np.linalg.eigh(a)
    if np.linalg.det(V) < 0:
        V[:, 2] = -V[:, 2]
    exact = [sp.nsimplify(float(x), rational=True, tolerance=RATIONAL_RTOL) for x in w]
    if all((m - e * sp.eye(3)).det() == 0 for e in exact):
        moments = tuple(exact)
    else:
        moments = tuple(sp.Float(float(x)) for x in w)
    return PrincipalAxes((moments[0], moments[1], moments[2]), sp.ImmutableMatrix(V))


def radius_of_gyration(inertia: Any, mass: Any, direction: Any) -> sp.Expr:
    """Radius of gyration about a unit direction n: ``k_n = sqrt(n^T I n / M)`` (eq. 8.74-8.75).

    Examples
    --------
    >>> radius_of_gyration(sphere(1).inertia, sphere(1).mass, [0, 0, 1])
    sqrt(10)/5
    """
    n = _vec3(direction, "direction")
    In = (n.T * _mat3(inertia, "inertia") * n)[0]
    return sp.sqrt(_tidy(In / sp.sympify(mass)))


def inertia_ellipsoid_axes(
    inertia: Any, *, a: Any = 1
) -> tuple[tuple[sp.Expr, ...], sp.ImmutableMatrix]:
    """Semi-axes of the inertia ellipsoid ``r^T I r = a`` (eq. 8.76-8.79): ``sqrt(a / I_i)``.

    Returns the semi-axis lengths and the principal axes (columns) they lie on.
    The distance to the surface along n is ``sqrt(a) / (sqrt(M) k_n)``.

    Raises
    ------
    ValidationError
        If a principal moment is zero (the ellipsoid is unbounded).

    Examples
    --------
    >>> inertia_ellipsoid_axes([[4, 0, 0], [0, 4, 0], [0, 0, 1]])[0]
    (1/2, 1/2, 1)
    """
    pa = principal_axes(inertia)
    if any(mo == 0 for mo in pa.moments):
        raise ValidationError("Expected positive principal moments for the inertia ellipsoid")
    return tuple(sp.sqrt(sp.sympify(a) / mo) for mo in pa.moments), pa.axes


def kinetic_energy(mass: Any, velocity: Any, inertia: Any, omega: Any) -> sp.Expr:
    """Kinetic energy ``T = 1/2 M v.v + 1/2 w^T I w`` (velocity of the centre of mass, eq. 8.104).

    Examples
    --------
    >>> import sympy as sp
    >>> w = sp.Symbol("w")
    >>> kinetic_energy(2, [1, 0, 0], sp.eye(3), [0, 0, w])
    w**2/2 + 1
    """
    v = _vec3(velocity, "velocity")
    w = _vec3(omega, "omega")
    Im = _mat3(inertia, "inertia")
    return sp.expand(sp.sympify(mass) * (v.T * v)[0] / 2 + (w.T * Im * w)[0] / 2)
