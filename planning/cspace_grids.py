"""Occupancy grids over configuration space, and the two-link arm (Mason 2001, 4.1; figure 4.5).

Configuration spaces that are not polygons are discretised: an
:class:`OccupancyGrid` marks each cell of a box free or occupied, and its
periodic axes give a torus its wrap-around neighbours. Grids are made from any
collision predicate (:func:`occupancy_grid`), from planar obstacles
(:func:`polygon_grid`) or for the two-link arm among obstacles
(:func:`two_link_cspace`, figure 4.5); :func:`free_components` labels the
connected free regions (what a complete planner on the grid can reach).

Examples
--------
>>> import numpy as np
>>> from mechmanip.planning.cspace_grids import polygon_grid, free_components
>>> grid = polygon_grid([[4, 0], [6, 0], [6, 10], [4, 10]], [0, 0], [10, 10], (10, 10))
>>> free_components(grid)[0]  # the wall cuts the box in two
2
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass

import numpy as np
import shapely

from mechmanip._values import ArrayValue
from mechmanip.errors import ShapeError, ValidationError
from mechmanip.planning.cobstacles import Geometry, as_count, obstacle_geometry
from mechmanip.typing import ArrayLike, BoolArray, FloatArray, IntArray
from mechmanip.validation import as_finite_array, as_positive, as_vector, frozen_copy

__all__ = [
    "OccupancyGrid",
    "free_components",
    "occupancy_grid",
    "polygon_grid",
    "two_link_cspace",
    "two_link_points",
]


@dataclass(frozen=True, slots=True, eq=False)
class OccupancyGrid(ArrayValue):
    """A regular grid over a box of configuration space, each cell free or occupied.

    Cell ``i`` along axis ``d`` has centre ``lower[d] + (i + 1/2) step[d]`` with
    ``step = (upper - lower) / shape``. A periodic axis wraps around (the last
    cell neighbours the first), as for joint angles on the torus of figure 4.5.

    Attributes
    ----------
    lower, upper : numpy.ndarray, shape (d,)
        Box bounds, ``lower < upper``.
    occupied : numpy.ndarray of bool, shape (n_1, ..., n_d)
        True where the cell is a collision.
    periodic : tuple of bool
        Which axes wrap around.

    Examples
    --------
    >>> g = OccupancyGrid([0, 0], [4, 2], np.zeros((4, 2), bool), (True, False))
    >>> g.center((3, 0)), sorted(g.neighbors((3, 0)))
    (array([3.5, 0.5]), [(0, 0), (2, 0), (3, 1)])
    """

    lower: FloatArray
    upper: FloatArray
    occupied: BoolArray
    periodic: tuple[bool, ...]

    def __post_init__(self) -> None:
        occ = np.array(self.occupied, dtype=bool, copy=True)
        d = occ.ndim
        lo = as_vector(self.lower, d, name="lower")
        hi = as_vector(self.upper, d, name="upper")
        if d < 1 or min(occ.shape) < 1:
            raise ShapeError(f"Expected a non-empty occupancy array, got shape {occ.shape}")
        if np.any(hi <= lo):
            raise ValidationError(f"Expected lower < upper, got lower {lo} and upper {hi}")
        per = tuple(bool(p) for p in self.periodic)
        if len(per) != d:
            raise ShapeError(f"Expected {d} periodic flags, got {len(per)}")
        occ.setflags(write=False)
        object.__setattr__(self, "occupied", occ)
        object.__setattr__(self, "lower", frozen_copy(lo))
        object.__setattr__(self, "upper", frozen_copy(hi))
        object.__setattr__(self, "periodic", per)

    @property
    def shape(self) -> tuple[int, ...]:
        """Cells along each axis.

        Examples
        --------
        >>> OccupancyGrid([0], [1], np.zeros(5, bool), (False,)).shape
        (5,)
        """
        return tuple(int(n) for n in self.occupied.shape)

    @property
    def step(self) -> FloatArray:
        """Cell size along each axis.

        Examples
        --------
        >>> OccupancyGrid([0], [1], np.zeros(5, bool), (False,)).step
        array([0.2])
        """
        return (self.upper - self.lower) / np.array(self.shape, dtype=np.float64)

    def center(self, index: Sequence[int]) -> FloatArray:
        """The configuration at the centre of a cell.

        Examples
        --------
        >>> OccupancyGrid([0], [1], np.zeros(5, bool), (False,)).center((0,))
        array([0.1])
        """
        i = np.asarray(index, dtype=np.float64)
        return np.asarray(self.lower + (i + 0.5) * self.step, dtype=np.float64)

    def centers(self) -> FloatArray:
        """All cell centres, shape ``(n_1, ..., n_d, d)``.

        Examples
        --------
        >>> OccupancyGrid([0, 0], [2, 1], np.zeros((2, 1), bool), (False, False)).centers()[:, 0]
        array([[0.5, 0.5],
               [1.5, 0.5]])
        """
        axes = [
            self.lower[k] + (np.arange(n) + 0.5) * self.step[k] for k, n in enumerate(self.shape)
        ]
        return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)

    def index(self, configuration: ArrayLike) -> tuple[int, ...] | None:
        """The cell containing a configuration (periodic axes wrap), or None outside the box.

        Examples
        --------
        >>> g = OccupancyGrid([0, 0], [4, 2], np.zeros((4, 2), bool), (True, False))
        >>> g.index([4.5, 1.2]), g.index([1.0, 2.5])
        ((0, 1), None)
        """
        q = as_vector(configuration, len(self.shape), name="configuration")
        out = []
        for k, n in enumerate(self.shape):
            t = (q[k] - self.lower[k]) / self.step[k]
            if self.periodic[k]:
                i = math.floor(t) % n
            else:
                if t < 0.0 or t > n:
                    return None
                i = min(math.floor(t), n - 1)
            out.append(i)
        return tuple(out)

    def neighbors(self, index: Sequence[int]) -> Iterator[tuple[int, ...]]:
        """The ``2 d`` face neighbours of a cell, wrapping periodic axes and clipping others.

        Examples
        --------
        >>> g = OccupancyGrid([0], [1], np.zeros(3, bool), (False,))
        >>> list(g.neighbors((0,)))
        [(1,)]
        """
        idx = tuple(int(i) for i in index)
        for k, n in enumerate(self.shape):
            for delta in (-1, 1):
                j = idx[k] + delta
                if self.periodic[k]:
                    j %= n
                elif not 0 <= j < n:
                    continue
                if j == idx[k]:
                    continue
                yield (*idx[:k], j, *idx[k + 1 :])

    def is_free(self, index: Sequence[int]) -> bool:
        """Whether a cell is free.

        Examples
        --------
        >>> OccupancyGrid([0], [1], np.array([True, False]), (False,)).is_free((1,))
        True
        """
        return not bool(self.occupied[tuple(int(i) for i in index)])


def occupancy_grid(
    collides: Callable[[FloatArray], bool],
    lower: ArrayLike,
    upper: ArrayLike,
    shape: Sequence[int],
    *,
    periodic: Sequence[bool] | None = None,
) -> OccupancyGrid:
    """Sample a collision predicate at every cell centre.

    The grid is only as good as the sampling: a cell is marked by its centre,
    so thin obstacles between centres can be missed. For a point robot among
    polygons :func:`polygon_grid` marks cells conservatively instead.

    Parameters
    ----------
    collides : callable
        ``collides(q) -> bool`` for a configuration ``q`` of shape ``(d,)``.
    lower, upper : array_like, shape (d,)
        Bounds of the box.
    shape : sequence of int
        Cells along each axis.
    periodic : sequence of bool, optional
        Which axes wrap around (default none).

    Returns
    -------
    OccupancyGrid

    Examples
    --------
    >>> g = occupancy_grid(lambda q: q[0] > 0.5, [0], [1], [4])
    >>> g.occupied
    array([False, False,  True,  True])
    """
    d = len(shape)
    lo = as_vector(lower, d, name="lower")
    hi = as_vector(upper, d, name="upper")
    per = tuple(periodic) if periodic is not None else (False,) * d
    dims = tuple(as_count(n, name="cells") for n in shape)
    blank = OccupancyGrid(lo, hi, np.zeros(dims, dtype=bool), per)
    centres = blank.centers().reshape(-1, d)
    occ = np.array([bool(collides(q)) for q in centres], dtype=bool).reshape(dims)
    return OccupancyGrid(lo, hi, occ, per)


def polygon_grid(
    obstacles: ArrayLike | Sequence[ArrayLike] | Geometry,
    lower: ArrayLike,
    upper: ArrayLike,
    shape: tuple[int, int],
    *,
    conservative: bool = True,
) -> OccupancyGrid:
    """Occupancy grid of a point robot among polygons (or a translating robot's C-obstacles).

    Parameters
    ----------
    obstacles : polygon, sequence of polygons, or shapely geometry
        The (C-space) obstacles.
    lower, upper : array_like, shape (2,)
        The box of the plane covered.
    shape : (int, int)
        Cells along x and y.
    conservative : bool
        If True (default) a cell is occupied when its closed square touches an
        obstacle, so the straight segment between the centres of two
        face-adjacent free cells never meets an obstacle; if False only cell
        centres are tested.

    Returns
    -------
    OccupancyGrid
        Non-periodic, indexed ``[ix, iy]``.

    Examples
    --------
    >>> g = polygon_grid([[1, 1], [2, 1], [2, 2], [1, 2]], [0, 0], [3, 3], (3, 3))
    >>> g.occupied.astype(int)
    array([[1, 1, 1],
           [1, 1, 1],
           [1, 1, 1]])
    >>> polygon_grid([[1, 1], [2, 1], [2, 2], [1, 2]], [0, 0], [3, 3], (3, 3),
    ...              conservative=False).occupied.astype(int)
    array([[0, 0, 0],
           [0, 1, 0],
           [0, 0, 0]])
    """
    geom = obstacle_geometry(obstacles)
    dims = (as_count(shape[0], name="cells"), as_count(shape[1], name="cells"))
    blank = OccupancyGrid(
        as_vector(lower, 2, name="lower"),
        as_vector(upper, 2, name="upper"),
        np.zeros(dims, dtype=bool),
        (False, False),
    )
    c = blank.centers().reshape(-1, 2)
    if conservative:
        h = blank.step / 2
        boxes = shapely.box(c[:, 0] - h[0], c[:, 1] - h[1], c[:, 0] + h[0], c[:, 1] + h[1])
        occ = shapely.intersects(boxes, geom)
    else:
        occ = shapely.intersects_xy(geom, c[:, 0], c[:, 1])
    return OccupancyGrid(
        blank.lower, blank.upper, np.asarray(occ, bool).reshape(dims), (False,) * 2
    )


def two_link_points(
    link_lengths: ArrayLike, joint_angles: ArrayLike, *, base: ArrayLike = (0.0, 0.0)
) -> FloatArray:
    """Return the base, elbow and tip of a planar two-link arm.

    ``theta1`` is the first link's angle from the x axis, ``theta2`` the
    second link's angle relative to the first (figure 4.5).

    Parameters
    ----------
    link_lengths : array_like, shape (2,)
        ``(l1, l2)``, positive.
    joint_angles : array_like, shape (2,) or (n, 2)
        ``(theta1, theta2)`` in radians, one pair or a batch.
    base : array_like, shape (2,)
        Position of the first joint.

    Returns
    -------
    numpy.ndarray, shape (3, 2) or (n, 3, 2)

    Examples
    --------
    >>> two_link_points([1, 1], [np.pi / 2, -np.pi / 2]).round(12) + 0.0
    array([[0., 0.],
           [0., 1.],
           [1., 1.]])
    """
    lengths = as_vector(link_lengths, 2, name="link_lengths")
    for k in range(2):
        as_positive(lengths[k], name=f"link_lengths[{k}]")
    q = as_finite_array(joint_angles, name="joint_angles")
    if q.shape[-1:] != (2,) or q.ndim > 2:
        raise ShapeError(
            f"Expected joint_angles of shape (2,) or (n, 2), got an array of shape {q.shape}"
        )
    b = as_vector(base, 2, name="base")
    qq = q.reshape(-1, 2)
    t1, t12 = qq[:, 0], qq[:, 0] + qq[:, 1]
    elbow = b + lengths[0] * np.stack([np.cos(t1), np.sin(t1)], axis=1)
    tip = elbow + lengths[1] * np.stack([np.cos(t12), np.sin(t12)], axis=1)
    pts = np.stack([np.broadcast_to(b, elbow.shape), elbow, tip], axis=1)
    return pts[0] if q.ndim == 1 else pts


def two_link_cspace(
    link_lengths: ArrayLike,
    obstacles: ArrayLike | Sequence[ArrayLike] | Geometry,
    shape: tuple[int, int] = (120, 120),
    *,
    base: ArrayLike = (0.0, 0.0),
) -> OccupancyGrid:
    """Sample the C-space of a planar two-link arm on a grid of joint angles (figure 4.5).

    The links are segments; a configuration collides when either link touches
    an obstacle. Both axes cover ``[-pi, pi)`` and are periodic: the C-space
    is a torus, flattened as in the book, and :meth:`OccupancyGrid.neighbors`
    wraps around. Obstacles between sampled angles can be missed; refine
    ``shape`` to check.

    Parameters
    ----------
    link_lengths : array_like, shape (2,)
        ``(l1, l2)``.
    obstacles : polygon, sequence of polygons, or shapely geometry
        Obstacles in the workspace.
    shape : (int, int)
        Samples of ``theta1`` and ``theta2`` (default 120 x 120, 3 degrees).
    base : array_like, shape (2,)
        Position of the first joint.

    Returns
    -------
    OccupancyGrid
        Indexed ``[i1, i2]``, both axes periodic.

    References
    ----------
    Mason 2001, section 4.1, example 5, figure 4.5; exercise 4.6.

    Examples
    --------
    >>> g = two_link_cspace([1, 1], [[1.5, -0.25], [2.5, -0.25], [2.5, 0.25], [1.5, 0.25]],
    ...                     (36, 36))
    >>> g.periodic, g.is_free(g.index([0.0, 0.0])), g.is_free(g.index([np.pi / 2, 0.0]))
    ((True, True), False, True)
    """
    geom = obstacle_geometry(obstacles)
    dims = (as_count(shape[0], name="cells"), as_count(shape[1], name="cells"))
    pi = np.full(2, np.pi)
    blank = OccupancyGrid(-pi, pi, np.zeros(dims, bool), (True, True))
    q = blank.centers().reshape(-1, 2)
    pts = two_link_points(link_lengths, q, base=base)
    lines = shapely.linestrings(pts)
    occ = np.asarray(shapely.intersects(lines, geom), dtype=bool).reshape(dims)
    return OccupancyGrid(blank.lower, blank.upper, occ, (True, True))


def free_components(grid: OccupancyGrid) -> tuple[int, IntArray]:
    """Label the connected components of the free cells (face neighbours, wrapping periodic axes).

    Parameters
    ----------
    grid : OccupancyGrid

    Returns
    -------
    count : int
        Number of free components.
    labels : numpy.ndarray of int, shape ``grid.shape``
        ``-1`` on occupied cells, otherwise the component number ``0 .. count-1``.

    References
    ----------
    Mason 2001, exercise 4.6 (components of the free space on the torus).

    Examples
    --------
    A wall across a periodic axis does not disconnect it; a second wall does:

    >>> occ = np.zeros((6, 1), bool); occ[2] = True
    >>> free_components(OccupancyGrid([0, 0], [6, 1], occ, (True, False)))[0]
    1
    >>> occ[5] = True
    >>> free_components(OccupancyGrid([0, 0], [6, 1], occ, (True, False)))[0]
    2
    """
    labels = np.full(grid.shape, -1, dtype=np.int64)
    count = 0
    for start in zip(*np.nonzero(~grid.occupied), strict=True):
        s = tuple(int(i) for i in start)
        if labels[s] >= 0:
            continue
        labels[s] = count
        stack = [s]
        while stack:
            cell = stack.pop()
            for nb in grid.neighbors(cell):
                if labels[nb] < 0 and not grid.occupied[nb]:
                    labels[nb] = count
                    stack.append(nb)
        count += 1
    return count, labels
