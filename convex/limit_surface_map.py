"""The maximum-power map of a planar slider: twist to frictional load (Mason 2001, section 6.6).

A slider on its support distribution (:mod:`mechmanip.convex.support_distributions`)
moving with the planar twist ``q = (vx, vy, omega)`` (velocity of the body point
at the origin, then angular velocity) applies to the support the *frictional
load*

    p(q) = sum_i mu N_i J_i^T v_i / |v_i|,   v_i = J_i q = (vx - omega y_i, vy + omega x_i),

with ``J_i^T f = (fx, fy, x_i fy - y_i fx)`` (eq. 6.13-6.14 and 6.24-6.25 with
the book's sign change for loads; the force of friction *on the slider* is
``-p``). A support at rest (``v_i = 0``, rotation about that point) may carry
any force of magnitude up to ``mu N_i``: the load is then a set, a flat facet
of the limit surface. The support function of the limit set is the dissipated
power ``h(q) = sum_i mu N_i |J_i q|``, and the load of a twist maximises
power (the maximum-power inequality, eq. 6.34).

Examples
--------
>>> from mechmanip.convex.support_distributions import barbell
>>> frictional_load(barbell(), [1.0, 0.0, 0.0]).load
array([2., 0., 0.])
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.convex.support_distributions import (
    SupportDistribution,
)
from mechmanip.errors import ValidationError
from mechmanip.tolerances import GEOMETRY_ATOL, INTERIOR_POINT_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_vector, frozen_copy

__all__ = [
    "LoadSet",
    "dissipated_power",
    "friction_on_slider",
    "frictional_load",
    "load_jacobians",
]


def load_jacobians(points: ArrayLike) -> FloatArray:
    """The maps ``J_i``: twist ``(vx, vy, omega)`` to the velocity of point ``r_i``.

    ``J_i^T`` maps a force at ``r_i`` to the wrench ``(fx, fy, x fy - y fx)``.

    Examples
    --------
    >>> load_jacobians([[1.0, 2.0]])[0]
    array([[ 1.,  0., -2.],
           [ 0.,  1.,  1.]])
    """
    pts = as_finite_array(points, name="points", shape=(None, 2))
    n = pts.shape[0]
    jac = np.zeros((n, 2, 3))
    jac[:, 0, 0] = 1.0
    jac[:, 1, 1] = 1.0
    jac[:, 0, 2] = -pts[:, 1]
    jac[:, 1, 2] = pts[:, 0]
    return jac


def dissipated_power(support: SupportDistribution, twist: ArrayLike) -> float:
    """The support function ``h(q) = sum_i mu N_i |v_i|`` of the limit surface.

    It is the frictional power of the twist, the largest ``p . q`` over all
    loads ``p`` in the limit surface (eq. 6.31-6.34).

    Examples
    --------
    >>> from mechmanip.convex.support_distributions import barbell
    >>> dissipated_power(barbell(), [0, 0, 1])
    2.0
    """
    q = as_vector(twist, 3, name="twist (vx, vy, omega)")
    v = load_jacobians(support.points) @ q
    return float(support.radii @ np.linalg.norm(v, axis=1))


@dataclass(frozen=True, slots=True, eq=False)
class LoadSet(ArrayValue):
    """The frictional load(s) of a twist: a point, or a flat facet of the limit surface.

    The set is ``load + sum_k {A_k u : |u| <= 1}`` over the supports ``k`` at
    rest; each ``A_k = mu N_k J_k^T`` maps the unit disc to an elliptical disc
    of loads (section 6.6, the barbell's facets).

    Attributes
    ----------
    twist : numpy.ndarray, shape (3,)
    load : numpy.ndarray, shape (3,)
        The load with zero force at the supports at rest (the facet centre).
    stationary : tuple of int
        Indices of the supports at rest.
    disc_axes : numpy.ndarray, shape (k, 3, 2)
        ``A_k`` for each stationary support.

    Examples
    --------
    >>> from mechmanip.convex.support_distributions import barbell
    >>> s = frictional_load(barbell(), [1.0, 0.0, 1.0])   # about the support (0, 1)
    >>> s.unique, s.stationary, s.load
    (False, (1,), array([1., 0., 1.]))
    """

    twist: FloatArray
    load: FloatArray
    stationary: tuple[int, ...]
    disc_axes: FloatArray

    @property
    def unique(self) -> bool:
        """True when the twist has one load (no support at rest)."""
        return len(self.stationary) == 0

    def sample(self, count: int, *, seed: int = 0) -> FloatArray:
        """Random loads of the set (uniform in each disc), shape ``(count, 3)``.

        Examples
        --------
        >>> from mechmanip.convex.support_distributions import barbell
        >>> frictional_load(barbell(), [1.0, 0.0, 0.0]).sample(2)
        array([[2., 0., 0.],
               [2., 0., 0.]])
        """
        rng = np.random.default_rng(seed)
        out = np.tile(self.load, (count, 1))
        for axes in self.disc_axes:
            ang = rng.uniform(0.0, 2.0 * math.pi, count)
            rad = np.sqrt(rng.uniform(0.0, 1.0, count))
            u = np.stack([rad * np.cos(ang), rad * np.sin(ang)], axis=1)
            out += u @ axes.T
        return out

    def contains(self, load: ArrayLike, *, atol: float = INTERIOR_POINT_ATOL) -> bool:
        """Whether ``load`` belongs to the set (a small SOCP when several discs).

        Examples
        --------
        >>> from mechmanip.convex.support_distributions import barbell
        >>> frictional_load(barbell(), [1.0, 0.0, 1.0]).contains([2.0, 0.0, 0.0])
        True
        """
        p = as_vector(load, 3, name="load") - self.load
        k = len(self.stationary)
        if k == 0:
            return bool(np.linalg.norm(p) <= atol * max(1.0, float(np.abs(self.load).max())))
        a = np.hstack(list(self.disc_axes))
        u, *_ = np.linalg.lstsq(a, p, rcond=None)
        if k == 1:
            ok_fit = np.linalg.norm(a @ u - p) <= atol * max(1.0, float(np.abs(p).max()))
            return bool(ok_fit and np.linalg.norm(u) <= 1.0 + atol)
        scale = max(1.0, float(np.abs(a).max()))
        best = _disc_sum_distance(self.disc_axes, p)
        return bool(best <= atol * scale)


def _disc_sum_distance(disc_axes: FloatArray, target: FloatArray) -> float:
    from mechmanip.convex.socp import project_onto_cone_sum

    # sum_k A_k u_k with |u_k| <= 1: homogenise as cones (t_k, u_k), t_k = 1.
    blocks = []
    k = disc_axes.shape[0]
    for i, axes in enumerate(disc_axes):
        blk = np.zeros((3 + k, 3))
        blk[:3, 1:] = axes
        blk[3 + i, 0] = 1.0
        blocks.append(blk)
    tgt = np.concatenate([target, np.ones(k)])
    return project_onto_cone_sum(blocks, tgt).distance


def frictional_load(
    support: SupportDistribution, twist: ArrayLike, *, atol: float = GEOMETRY_ATOL
) -> LoadSet:
    """The frictional load of a twist (eq. 6.24-6.25 with the load sign; section 6.6).

    ``p = sum_i mu N_i J_i^T v_i/|v_i|`` over the moving supports; supports
    with ``|v_i| <= atol |q|`` are at rest and contribute a disc (a facet).

    Parameters
    ----------
    support : SupportDistribution
    twist : array_like, shape (3,)
        ``(vx, vy, omega)``, non-zero.
    atol : float
        Relative speed below which a support counts as at rest.

    Returns
    -------
    LoadSet

    Raises
    ------
    ValidationError
        For the zero twist (a slider at rest may carry any load in ``LS``).

    Examples
    --------
    >>> from mechmanip.convex.support_distributions import barbell
    >>> frictional_load(barbell(), [0.0, 1.0, 0.0]).load
    array([0., 2., 0.])
    """
    q = as_vector(twist, 3, name="twist (vx, vy, omega)")
    scale = float(np.linalg.norm(q))
    if scale == 0.0:
        raise ValidationError(
            "Expected a non-zero twist, got (0, 0, 0): at rest any load of the "
            "limit set is possible"
        )
    jac = load_jacobians(support.points)
    v = jac @ q
    speed = np.linalg.norm(v, axis=1)
    size = max(1.0, float(np.abs(support.points).max()))
    still = (speed <= atol * scale * size) & (support.forces > 0.0)
    moving = ~still & (support.forces > 0.0)
    f = np.zeros_like(v)
    f[moving] = v[moving] / speed[moving, None] * support.radii[moving, None]
    load = np.einsum("nij,ni->j", jac, f)
    idx = tuple(int(i) for i in np.flatnonzero(still))
    axes = np.array([support.radii[i] * jac[i].T for i in idx]).reshape(len(idx), 3, 2)
    return LoadSet(frozen_copy(q), frozen_copy(load + 0.0), idx, frozen_copy(axes))


def friction_on_slider(support: SupportDistribution, twist: ArrayLike) -> FloatArray:
    """Force and moment of friction *on the slider* (eq. 6.13-6.14, 6.24-6.25).

    The negative of the frictional load; the supports at rest contribute zero.

    Examples
    --------
    >>> from mechmanip.convex.support_distributions import barbell
    >>> friction_on_slider(barbell(), [0.0, 0.0, 1.0])   # opposes the rotation
    array([ 0.,  0., -2.])
    """
    return np.asarray(-frictional_load(support, twist).load + 0.0, dtype=np.float64)
