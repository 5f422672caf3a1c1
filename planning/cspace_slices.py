"""C-space obstacles of a rotating polygon, as slices of constant orientation (Mason 2001, 4.1).

A robot that translates and rotates has a three-dimensional C-space
``(x, y, theta)``; for a fixed ``theta`` the slice of its C-obstacle is the
C-obstacle of the rotated robot, ``CO_{R(theta) A}(B)`` (figure 4.4, in
5-degree steps), computed by :func:`mechmanip.planning.cobstacles.cspace_obstacle`.

Examples
--------
>>> import numpy as np
>>> from mechmanip.planning.cspace_slices import cspace_slices
>>> s = cspace_slices([[0, 0], [1, 0], [0, 1]], [[2, 0], [3, 0], [2, 1]], [0.0, np.pi / 2])
>>> len(s.polygons), s.contains([1.5, 0.2, 0.0])
(2, True)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

from mechmanip._values import ArrayValue
from mechmanip.errors import ValidationError
from mechmanip.planning.cobstacles import as_points, cspace_obstacle, rotate_polygon
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_vector, frozen_copy

__all__ = ["CSpaceSlices", "cspace_slices"]


@dataclass(frozen=True, slots=True, eq=False)
class CSpaceSlices(ArrayValue):
    """C-space obstacle of a rotating and translating robot, as slices of constant ``theta``.

    Attributes
    ----------
    thetas : numpy.ndarray, shape (k,)
        Orientations of the slices (radians).
    polygons : tuple of numpy.ndarray
        ``polygons[i]`` is ``CO_A(B)`` with ``A`` rotated by ``thetas[i]``
        about its reference point (counter-clockwise vertices).

    Examples
    --------
    >>> s = cspace_slices([[0, 0], [1, 0], [0, 1]], [[3, 0], [4, 0], [3, 1]], [0.0, np.pi])
    >>> s.contains([2.5, 0.2, 0.0]), s.contains([2.5, 0.2, np.pi])
    (True, False)
    """

    thetas: FloatArray
    polygons: tuple[FloatArray, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "thetas", frozen_copy(self.thetas))
        object.__setattr__(self, "polygons", tuple(frozen_copy(p) for p in self.polygons))
        if len(self.polygons) != self.thetas.shape[0]:
            raise ValidationError(
                f"Expected one polygon per theta, got {len(self.polygons)} for "
                f"{self.thetas.shape[0]} angles"
            )

    def __eq__(self, other: object) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        assert isinstance(other, CSpaceSlices)
        return (
            np.array_equal(self.thetas, other.thetas)
            and len(self.polygons) == len(other.polygons)
            and all(
                np.array_equal(a, b) for a, b in zip(self.polygons, other.polygons, strict=True)
            )
        )

    def __hash__(self) -> int:
        return hash((self.thetas.tobytes(), tuple((p + 0.0).tobytes() for p in self.polygons)))

    def contains(self, configuration: ArrayLike) -> bool:
        """Whether ``(x, y, theta)`` collides, using the slice nearest in angle (mod 2 pi).

        Examples
        --------
        >>> s = cspace_slices([[0, 0], [1, 0], [0, 1]], [[3, 0], [4, 0], [3, 1]], [0.0])
        >>> s.contains([0, 0, 0])
        False
        """
        q = as_vector(configuration, 3, name="configuration")
        gap = np.abs(np.angle(np.exp(1j * (self.thetas - q[2]))))
        k = int(np.argmin(gap))
        return bool(shapely.intersects_xy(shapely.Polygon(self.polygons[k]), q[0], q[1]))


def cspace_slices(robot: ArrayLike, obstacle: ArrayLike, thetas: ArrayLike) -> CSpaceSlices:
    """Return ``CO_A(B)`` for the robot rotated to each angle (figure 4.4).

    Parameters
    ----------
    robot : array_like, shape (n, 2)
        Convex robot vertices relative to the reference point (the rotation centre).
    obstacle : array_like, shape (m, 2)
        Convex obstacle vertices.
    thetas : array_like, shape (k,)
        Orientations; the book's figure uses 5-degree steps.

    Returns
    -------
    CSpaceSlices

    References
    ----------
    Mason 2001, section 4.1, example 4, figure 4.4.

    Examples
    --------
    >>> tri = [[0, 0], [1, 0], [0, 1]]
    >>> s = cspace_slices(tri, [[2, 0], [3, 0], [2, 1]], np.deg2rad(np.arange(0, 360, 5)))
    >>> len(s.polygons)
    72
    """
    th = as_finite_array(thetas, name="thetas", shape=(None,))
    a = as_points(robot, "robot")
    polys = tuple(cspace_obstacle(rotate_polygon(a, float(t)), obstacle) for t in th)
    return CSpaceSlices(th, polys)
