"""Exact mass properties of the model's shapes, the symbolic counterpart of RigidBody.from_shape.

Mason 2001, section 8.6. The numeric model computes a uniform body's mass,
centre of mass and inertia from a :mod:`mechmanip.geometry` shape in floating
point (:meth:`mechmanip.RigidBody.from_shape`, :meth:`Polygon.inertia
<mechmanip.geometry.Polygon.inertia>`). Here the same quantities are
integrated exactly, in SymPy:

* :func:`shape_mass_properties` takes a shape (``Polygon``, ``Disc``, ``Box``,
  ``Sphere``; its float coordinates become the rationals they print as, with
  ``sympy.nsimplify``) and returns a
  :class:`~mechmanip.symbolic.inertia.MassProperties` that remembers the shape,
  so :meth:`~mechmanip.symbolic.inertia.MassProperties.to_body` gives the
  numeric :class:`~mechmanip.RigidBody`;
* :func:`polygon_lamina` and :func:`disc_lamina` take symbolic dimensions (a
  planar shape is a lamina in the plane ``z = 0``: its planar moment is
  ``inertia[2, 2]``); solids use :func:`~mechmanip.symbolic.inertia.box` and
  :func:`~mechmanip.symbolic.inertia.sphere`.

Examples
--------
>>> from mechmanip.geometry import Polygon
>>> from mechmanip.symbolic.shape_inertia import shape_mass_properties
>>> p = shape_mass_properties(Polygon.rectangle(2.0, 1.0))
>>> p.mass, p.inertia[2, 2]
(2, 5/6)
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import sympy as sp

from mechmanip.errors import ShapeError, ValidationError
from mechmanip.geometry import Box, Disc, Polygon, Shape, Sphere
from mechmanip.symbolic.inertia import MassProperties, box, sphere

__all__ = ["disc_lamina", "polygon_lamina", "shape_mass_properties"]


def _exact(x: Any) -> sp.Expr:
    """A SymPy number or expression; floats become the rationals they print as."""
    return sp.nsimplify(float(x), rational=True) if isinstance(x, float) else sp.sympify(x)


def _moved(props: MassProperties, center: Sequence[Any], shape: Shape | None) -> MassProperties:
    c = [_exact(float(v)) for v in center] + [sp.Integer(0)] * (3 - len(center))
    return MassProperties(
        props.mass, sp.ImmutableMatrix(props.center + sp.Matrix(c)), props.inertia, shape
    )


def polygon_lamina(vertices: Sequence[Sequence[Any]], *, density: Any = 1) -> MassProperties:
    """Exact mass properties of a uniform polygonal lamina in ``z = 0`` (Green's theorem).

    With ``c_i = x_i y_{i+1} - x_{i+1} y_i`` over the counter-clockwise
    vertices: area ``A = (1/2) sum c_i``, first moments
    ``(1/6) sum (x_i + x_{i+1}) c_i`` (and for y), second moments
    ``int x^2 = (1/12) sum (x_i^2 + x_i x_{i+1} + x_{i+1}^2) c_i`` (and for y),
    ``int x y = (1/24) sum (x_i y_{i+1} + 2 x_i y_i + 2 x_{i+1} y_{i+1} +
    x_{i+1} y_i) c_i``; the inertia about the origin is
    ``[[int y^2, -int xy, 0], [-int xy, int x^2, 0], [0, 0, int x^2 + y^2]]``
    times the density, moved to the centre of mass (eq. 8.80).

    Parameters
    ----------
    vertices : sequence of (x, y)
        At least three, counter-clockwise; numbers or symbols (floats become
        rationals).
    density : sympy expression
        Mass per unit area.

    Returns
    -------
    MassProperties
        Without a shape (use :func:`shape_mass_properties` for a ``Polygon``).

    Raises
    ------
    ShapeError
        Fewer than three 2-D vertices.
    ValidationError
        A numeric area that is not positive (clockwise or degenerate).

    Examples
    --------
    >>> import sympy as sp
    >>> a, b = sp.symbols("a b", positive=True)
    >>> sq = polygon_lamina([(0, 0), (a, 0), (a, b), (0, b)])
    >>> sq.mass, sq.center.T, sp.factor(sq.inertia[2, 2])
    (a*b, Matrix([[a/2, b/2, 0]]), a*b*(a**2 + b**2)/12)
    """
    pts = [tuple(_exact(c) for c in v) for v in vertices]
    if len(pts) < 3 or any(len(v) != 2 for v in pts):
        raise ShapeError("Expected at least three (x, y) vertices")
    rho = sp.sympify(density)
    area = sx = sy = sxx = syy = sxy = sp.Integer(0)
    for (x0, y0), (x1, y1) in zip(pts, pts[1:] + pts[:1], strict=True):
        c = x0 * y1 - x1 * y0
        area += c / 2
        sx += (x0 + x1) * c / 6
        sy += (y0 + y1) * c / 6
        sxx += (x0 * x0 + x0 * x1 + x1 * x1) * c / 12
        syy += (y0 * y0 + y0 * y1 + y1 * y1) * c / 12
        sxy += (x0 * y1 + 2 * x0 * y0 + 2 * x1 * y1 + x1 * y0) * c / 24
    area = sp.factor(sp.expand(area))
    if area.is_number and not area.is_positive:
        raise ValidationError(f"Expected counter-clockwise vertices enclosing area, got {area}")
    mass = sp.factor(rho * area)
    cx, cy = sp.factor(sp.expand(sx) / area), sp.factor(sp.expand(sy) / area)
    # second moments about the centre of mass (parallel axis theorem, eq. 8.80)
    ixx = sp.factor(sp.expand(rho * (syy - area * cy**2)))
    iyy = sp.factor(sp.expand(rho * (sxx - area * cx**2)))
    ixy = sp.factor(sp.expand(rho * (sxy - area * cx * cy)))
    inertia = sp.ImmutableMatrix([[ixx, -ixy, 0], [-ixy, iyy, 0], [0, 0, sp.factor(ixx + iyy)]])
    return MassProperties(mass, sp.ImmutableMatrix([cx, cy, 0]), inertia)


def disc_lamina(radius: Any, *, density: Any = 1) -> MassProperties:
    """Exact mass properties of a uniform disc lamina in ``z = 0``, centred at the origin.

    Integrated in polar coordinates: ``M = rho pi R^2``, ``Ixx = Iyy = M R^2 / 4``,
    ``Izz = M R^2 / 2``.

    Examples
    --------
    >>> import sympy as sp
    >>> R = sp.Symbol("R", positive=True)
    >>> d = disc_lamina(R)
    >>> d.mass, d.inertia.diagonal()
    (pi*R**2, Matrix([[pi*R**4/4, pi*R**4/4, pi*R**4/2]]))
    """
    r, t = sp.symbols("r t", real=True)
    R, rho = _exact(radius), sp.sympify(density)
    if R.is_number and not R.is_positive:
        raise ValidationError(f"Expected radius > 0, got {R}")

    def integral(f: sp.Expr) -> sp.Expr:
        return sp.factor(sp.integrate(sp.integrate(rho * f * r, (r, 0, R)), (t, 0, 2 * sp.pi)))

    mass = integral(sp.Integer(1))
    ixx = integral((r * sp.sin(t)) ** 2)
    iyy = integral((r * sp.cos(t)) ** 2)
    inertia = sp.ImmutableMatrix([[ixx, 0, 0], [0, iyy, 0], [0, 0, sp.factor(ixx + iyy)]])
    return MassProperties(mass, sp.ImmutableMatrix([0, 0, 0]), inertia)


def shape_mass_properties(shape: Shape, *, density: Any = 1) -> MassProperties:
    """Exact mass properties of a uniform body of a :mod:`mechmanip.geometry` shape.

    The exact counterpart of ``RigidBody.from_shape(shape, density=density)``:
    ``.to_body()`` of the result equals that body to rounding.

    Parameters
    ----------
    shape : Polygon, Disc, Box or Sphere
        The shape, in the body frame (float coordinates become rationals).
    density : sympy expression or number
        Mass per unit area (planar shapes) or volume (solids).

    Returns
    -------
    MassProperties
        With ``shape`` set; planar shapes are laminae in ``z = 0``.

    Raises
    ------
    ValidationError
        For a point set or an object that is not a shape.

    Examples
    --------
    >>> from mechmanip.geometry import Box, Sphere
    >>> shape_mass_properties(Box([1.0, 2.0, 2.0]), density=3).inertia.diagonal()
    Matrix([[8, 5, 5]])
    >>> shape_mass_properties(Sphere(0.5)).mass
    pi/6
    """
    if isinstance(shape, Polygon):
        return _moved(polygon_lamina(shape.vertices.tolist(), density=density), (0, 0), shape)
    if isinstance(shape, Disc):
        return _moved(disc_lamina(shape.radius, density=density), shape.center.tolist(), shape)
    if isinstance(shape, Box):
        a, b, c = (_exact(float(v)) for v in shape.size)
        return _moved(box(a, b, c, density=density), shape.center.tolist(), shape)
    if isinstance(shape, Sphere):
        return _moved(sphere(_exact(shape.radius), density=density), shape.center.tolist(), shape)
    raise ValidationError(
        f"Expected a Polygon, Disc, Box or Sphere, got {type(shape).__name__} "
        "(a point set has no mass distribution)"
    )
