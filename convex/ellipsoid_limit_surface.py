"""The ellipsoid approximation of the limit surface (exercise 6.6; Howe and Cutkosky 1996).

Examples
--------
>>> from mechmanip.convex.support_distributions import barbell
>>> e = fit_ellipsoid(barbell())
>>> round(e.level(e.load([0.0, 1.0, 0.5])), 12)
1.0
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.convex.limit_surface_features import sample_limit_surface
from mechmanip.convex.support_distributions import (
    SupportDistribution,
    center_of_friction,
)
from mechmanip.errors import SolverError, ValidationError
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_positive, as_vector, frozen_copy

__all__ = ["EllipsoidLimitSurface", "fit_ellipsoid"]


@dataclass(frozen=True, slots=True, eq=False)
class EllipsoidLimitSurface(ArrayValue):
    """``(fx^2 + fy^2)/a^2 + n_c^2/c^2 = 1`` about the centre of friction (exercise 6.6).

    ``a = b`` (part a: the projection on the force plane is the circle of
    radius ``mu f0``); the moment ``n_c`` is taken about ``center``. Part b:
    the twist of a load is the gradient ``(fx/a^2, fy/a^2, n_c/c^2)``; part c:
    the load of a twist ``(vx, vy, w)`` (at the centre) is
    ``(a^2 vx, a^2 vy, c^2 w) / sqrt(a^2 vx^2 + a^2 vy^2 + c^2 w^2)``.
    Twists and loads are given and returned in the slider frame (about the
    origin) and converted.

    Examples
    --------
    >>> e = EllipsoidLimitSurface(2.0, 1.0, [0.0, 0.0])
    >>> e.load([0.0, 0.0, 1.0]), e.twist([0.0, 0.0, 1.0])
    (array([0., 0., 1.]), array([0., 0., 1.]))
    """

    a: float
    c: float
    center: FloatArray

    def __post_init__(self) -> None:
        object.__setattr__(self, "a", as_positive(self.a, name="a"))
        object.__setattr__(self, "c", as_positive(self.c, name="c"))
        object.__setattr__(self, "center", frozen_copy(as_vector(self.center, 2, name="center")))

    def _to_center(self, twist: FloatArray) -> FloatArray:
        cx, cy = self.center
        return np.array([twist[0] - twist[2] * cy, twist[1] + twist[2] * cx, twist[2]])

    def load(self, twist: ArrayLike) -> FloatArray:
        """Load of a twist (part c), about the origin.

        Examples
        --------
        >>> EllipsoidLimitSurface(2.0, 1.0, [0, 0]).load([1.0, 0.0, 0.0])
        array([2., 0., 0.])
        """
        q = self._to_center(as_vector(twist, 3, name="twist"))
        m = np.array([self.a**2, self.a**2, self.c**2])
        den = math.sqrt(float(q @ (m * q)))
        if den == 0.0:
            raise ValidationError("Expected a non-zero twist, got (0, 0, 0)")
        p = m * q / den
        cx, cy = self.center
        return np.array([p[0], p[1], p[2] + cx * p[1] - cy * p[0]]) + 0.0

    def twist(self, load: ArrayLike) -> FloatArray:
        """Unit twist of a load (part b: the gradient of the ellipsoid), about the origin.

        Examples
        --------
        >>> EllipsoidLimitSurface(2.0, 1.0, [0, 0]).twist([0.0, 3.0, 0.0])
        array([0., 1., 0.])
        """
        p = as_vector(load, 3, name="load")
        cx, cy = self.center
        pc = np.array([p[0], p[1], p[2] - cx * p[1] + cy * p[0]])
        g = pc / np.array([self.a**2, self.a**2, self.c**2])
        if not np.any(g):
            raise ValidationError("Expected a non-zero load, got (0, 0, 0)")
        q = np.array([g[0] + g[2] * cy, g[1] - g[2] * cx, g[2]])
        return np.asarray(q / np.linalg.norm(q), dtype=np.float64) + 0.0

    def level(self, load: ArrayLike) -> float:
        """``(fx^2 + fy^2)/a^2 + n_c^2/c^2`` of a load (1 on the ellipsoid).

        Examples
        --------
        >>> EllipsoidLimitSurface(2.0, 1.0, [0, 0]).level([2.0, 0.0, 0.0])
        1.0
        """
        p = as_vector(load, 3, name="load")
        cx, cy = self.center
        n_c = p[2] - cx * p[1] + cy * p[0]
        return float((p[0] ** 2 + p[1] ** 2) / self.a**2 + n_c**2 / self.c**2)


def fit_ellipsoid(
    support: SupportDistribution, *, method: str = "extremes", samples: int = 200, seed: int = 0
) -> EllipsoidLimitSurface:
    """Fit the ellipsoid approximation of exercise 6.6 to a support distribution.

    ``method="extremes"`` matches the exact surface on its axes: ``a = mu f0``
    (pure translation, theorem 6.1) and ``c = sum_i mu N_i |r_i - r0|`` (pure
    rotation about the centre of friction ``r0``). ``method="least_squares"``
    fits ``1/a^2`` and ``1/c^2`` to loads of random twists.

    Examples
    --------
    >>> from mechmanip.convex.support_distributions import barbell
    >>> e = fit_ellipsoid(barbell())
    >>> e.a, e.c
    (2.0, 2.0)
    """
    r0 = center_of_friction(support)
    a = support.mu * support.total_force
    c = float(support.radii @ np.linalg.norm(support.points - r0, axis=1))
    if a <= 0.0 or c <= 0.0:
        raise ValidationError("Expected mu > 0 and supports away from the centre of friction")
    if method == "extremes":
        return EllipsoidLimitSurface(a, c, r0)
    if method != "least_squares":
        raise ValidationError(f"Expected method 'extremes' or 'least_squares', got {method!r}")
    loads = sample_limit_surface(support, samples, seed=seed)
    n_c = loads[:, 2] - r0[0] * loads[:, 1] + r0[1] * loads[:, 0]
    design = np.stack([loads[:, 0] ** 2 + loads[:, 1] ** 2, n_c**2], axis=1)
    coef, *_ = np.linalg.lstsq(design, np.ones(len(loads)), rcond=None)
    if np.any(coef <= 0):
        raise SolverError(f"Least-squares ellipsoid fit gave non-positive coefficients {coef}")
    return EllipsoidLimitSurface(1.0 / math.sqrt(coef[0]), 1.0 / math.sqrt(coef[1]), r0)
