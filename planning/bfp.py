"""Barraquand and Latombe's best-first planner (BFP) on a C-space grid (Mason 2001, section 4.1).

A regular grid over configuration space (:class:`~mechmanip.planning.cspace_grids.OccupancyGrid`),
a potential equal to the distance to the goal plus a penalty for being near
obstacles (:func:`potential_field`), and a best-first search that always
expands the open cell of lowest potential (:func:`best_first_planner`).

The result is a :class:`~mechmanip.results.Decision`: ``status`` is a
:class:`~mechmanip.results.Status` (``FOUND``, ``NO_PATH``,
``START_IN_COLLISION``, ``GOAL_IN_COLLISION``, ``LIMIT``), ``holds`` says
whether a path was found, ``stats`` counts the expansions, and ``path`` is the
re-checked certificate. Infeasible queries are results, never exceptions.

Examples
--------
>>> import numpy as np
>>> from mechmanip.planning.cspace_grids import polygon_grid
>>> from mechmanip.planning.bfp import best_first_planner
>>> grid = polygon_grid([[4, 0], [6, 0], [6, 7], [4, 7]], [0, 0], [10, 10], (20, 20))
>>> result = best_first_planner(grid, [1, 1], [9, 1])
>>> result.holds, bool(result.path[-1][0] > 8.5)
(True, True)
"""

from __future__ import annotations

import heapq
import itertools
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TypeVar

import numpy as np
from scipy import ndimage

from mechmanip._deprecation import renamed_keyword
from mechmanip._values import ArrayValue
from mechmanip.errors import CertificateError, ValidationError
from mechmanip.planning.cobstacles import as_count
from mechmanip.planning.cspace_grids import OccupancyGrid
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.tolerances import PLANNING_MAX_ITERATIONS
from mechmanip.typing import ArrayLike, BoolArray, FloatArray, IntArray
from mechmanip.validation import as_positive, as_vector

__all__ = [
    "MAX_EXPANSIONS",
    "NOT_RUN",
    "STATUS_WORDS",
    "BFPResult",
    "best_first_planner",
    "potential_field",
    "wrapped_difference",
]

#: Default bound on node expansions for every search
#: (:data:`mechmanip.tolerances.PLANNING_MAX_ITERATIONS`).
MAX_EXPANSIONS: int = PLANNING_MAX_ITERATIONS

#: The statistics of a planner result built by hand (no search ran).
NOT_RUN: SolverStats = SolverStats("none", "not run")

#: The planners' own status words (their ``SolverStats.status``), as spelled before 0.2.
STATUS_WORDS: dict[Status, str] = {
    Status.FOUND: "found",
    Status.NO_PATH: "no_path",
    Status.START_IN_COLLISION: "start_in_collision",
    Status.GOAL_IN_COLLISION: "goal_in_collision",
    Status.LIMIT: "limit",
}

_T = TypeVar("_T")


def wrapped_difference(a: FloatArray, b: FloatArray, periods: Sequence[float | None]) -> FloatArray:
    """``a - b`` with each periodic coordinate wrapped to ``[-period / 2, period / 2)``.

    Examples
    --------
    >>> wrapped_difference(np.array([0.5, 6.0]), np.array([0.0, 0.5]), [None, 2 * np.pi]).round(4)
    array([ 0.5   , -0.7832])
    """
    d = np.asarray(a - b, dtype=np.float64)
    for k, period in enumerate(periods):
        if period is not None:
            d[..., k] = (d[..., k] + period / 2) % period - period / 2
    return d


def potential_field(
    grid: OccupancyGrid,
    goal: ArrayLike,
    *,
    proximity_weight: float = 1.0,
    proximity_range: float | None = None,
) -> FloatArray:
    """The BFP potential on every cell: distance to goal plus an obstacle-proximity penalty.

    ``U(q) = |q - q_goal| + w max(0, rho - d(q))``, where ``d(q)`` is the
    distance from the cell centre to the nearest occupied cell centre (both in
    configuration units, wrapping periodic axes) and ``rho`` the range of the
    penalty. Occupied cells get ``+inf``.

    Parameters
    ----------
    grid : OccupancyGrid
    goal : array_like, shape (d,)
    proximity_weight : float
        ``w >= 0`` (default 1; 0 gives a pure distance-to-goal potential).
    proximity_range : float, optional
        ``rho > 0``; default three times the largest cell size.

    Returns
    -------
    numpy.ndarray, shape ``grid.shape``

    References
    ----------
    Mason 2001, section 4.1 (BFP; figure 4.6).

    Examples
    --------
    >>> g = OccupancyGrid([0], [5], np.array([0, 0, 0, 0, 1], bool), (False,))
    >>> potential_field(g, [0.5], proximity_range=2.0)
    array([ 0.,  1.,  2.,  4., inf])
    """
    d = len(grid.shape)
    q_goal = as_vector(goal, d, name="goal")
    w = as_positive(proximity_weight, name="proximity_weight", allow_zero=True)
    rho = (
        3.0 * float(np.max(grid.step))
        if proximity_range is None
        else as_positive(proximity_range, name="proximity_range")
    )
    periods = [float(grid.upper[k] - grid.lower[k]) if grid.periodic[k] else None for k in range(d)]
    dist_goal = np.linalg.norm(wrapped_difference(grid.centers(), q_goal, periods), axis=-1)
    free = ~grid.occupied
    if not np.any(grid.occupied):
        clearance = np.full(grid.shape, np.inf)
    else:
        reps = tuple(3 if p else 1 for p in grid.periodic)
        tiled = np.tile(free, reps)
        edt = ndimage.distance_transform_edt(tiled, sampling=grid.step)
        crop = tuple(
            slice(n, 2 * n) if p else slice(0, n)
            for n, p in zip(grid.shape, grid.periodic, strict=True)
        )
        clearance = np.asarray(edt, dtype=np.float64)[crop]
    potential = dist_goal + w * np.maximum(0.0, rho - clearance)
    return np.where(free, potential, np.inf)


@dataclass(frozen=True, slots=True, eq=False)
class BFPResult(Decision, ArrayValue):
    """Outcome of :func:`best_first_planner` (a :class:`~mechmanip.results.Decision`).

    Attributes
    ----------
    status : Status
        ``FOUND`` (``HOLDS``: a path, re-checked), ``NO_PATH`` (``FAILS``: the
        free component of the start does not hold the goal),
        ``START_IN_COLLISION`` / ``GOAL_IN_COLLISION``, or ``LIMIT`` (the
        expansion bound was reached first).
    path : numpy.ndarray, shape (k, d)
        The certificate: cell centres from the start cell to the goal cell
        (empty unless FOUND; one row when start and goal share a cell).
    cells : numpy.ndarray of int, shape (k, d)
        The grid indices of the path.
    visited : numpy.ndarray of bool, shape ``grid.shape``
        Cells marked visited by the search (the searched nodes).
    expanded : int
        Cells taken from the priority queue (also ``stats.iterations``).
    length : float
        Length of the path (periodic axes wrapped).
    stats : SolverStats
        ``solver="bfp"``, the planner's own status word, iterations = expansions
        and the seconds the search took.

    Examples
    --------
    >>> g = OccupancyGrid([0], [3], np.zeros(3, bool), (False,))
    >>> r = best_first_planner(g, [0.5], [2.5])
    >>> r.holds, r.path.ravel(), r.length, r.stats.iterations
    (True, array([0.5, 1.5, 2.5]), 2.0, 3)
    """

    status: Status
    path: FloatArray
    cells: IntArray
    visited: BoolArray
    expanded: int
    length: float = 0.0
    stats: SolverStats = NOT_RUN

    def __post_init__(self) -> None:
        if not isinstance(self.status, Status):
            raise ValidationError(f"Expected status as a Status, got {self.status!r}")
        self._freeze_arrays()

    @property
    def found(self) -> bool:
        """Deprecated: use :attr:`holds` (whether a path was found)."""
        return self._deprecated_holds("found")


def best_first_planner(
    grid: OccupancyGrid,
    start: ArrayLike,
    goal: ArrayLike,
    *,
    proximity_weight: float = 1.0,
    proximity_range: float | None = None,
    max_iterations: int | None = None,
    max_expansions: int | None = None,
) -> BFPResult:
    """Plan a path on a C-space grid with Barraquand and Latombe's best-first planner (BFP).

    The book's procedure: the open set starts with the start cell, marked
    visited; repeatedly the open cell of lowest potential
    (:func:`potential_field`) is removed; if it is the goal cell the path is
    read back through the parents; otherwise its unvisited free face
    neighbours (periodic axes wrap) are inserted and marked visited. BFP is
    complete on the grid but not optimal (exercise 4.7).

    Parameters
    ----------
    grid : OccupancyGrid
        The discretised C-space.
    start, goal : array_like, shape (d,)
        Configurations inside the grid box.
    proximity_weight, proximity_range : float
        Potential parameters, see :func:`potential_field`.
    max_iterations : int, optional
        Bound on cells removed from the queue (default
        :data:`~mechmanip.tolerances.PLANNING_MAX_ITERATIONS`, 200,000).
    max_expansions : int, optional
        Deprecated spelling of ``max_iterations``.

    Returns
    -------
    BFPResult
        ``START_IN_COLLISION`` / ``GOAL_IN_COLLISION`` when a query cell is
        occupied, ``NO_PATH`` when the free component of the start does not
        hold the goal, ``LIMIT`` when the bound is reached. A path is
        re-checked (free cells, each a face neighbour of the last) before it
        is returned.

    Raises
    ------
    ValidationError
        If ``start`` or ``goal`` lies outside a non-periodic axis of the grid.
    CertificateError
        If a path fails its re-check.

    References
    ----------
    Mason 2001, section 4.1, procedure BFP and figure 4.6.

    Examples
    --------
    >>> occ = np.zeros((5, 5), bool); occ[2, :] = True  # a wall: no way through
    >>> g = OccupancyGrid([0, 0], [5, 5], occ, (False, False))
    >>> best_first_planner(g, [0.5, 0.5], [4.5, 4.5]).status is Status.NO_PATH
    True
    >>> g = OccupancyGrid([0, 0], [5, 5], occ, (True, False))  # a torus-like wrap in x
    >>> r = best_first_planner(g, [0.5, 0.5], [4.5, 4.5])
    >>> r.holds, r.length, 2 in r.cells[:, 0]  # across the seam, never through the wall
    (True, 5.0, False)
    """
    started = time.perf_counter()
    d = len(grid.shape)
    bound = as_count(
        renamed_keyword(
            "best_first_planner",
            ("max_expansions", max_expansions),
            ("max_iterations", max_iterations),
            PLANNING_MAX_ITERATIONS,
        ),
        name="max_iterations",
    )
    s_idx = grid.index(as_vector(start, d, name="start"))
    g_idx = grid.index(as_vector(goal, d, name="goal"))
    if s_idx is None or g_idx is None:
        which = "start" if s_idx is None else "goal"
        raise ValidationError(f"Expected {which} inside the grid box {grid.lower} .. {grid.upper}")
    visited = np.zeros(grid.shape, dtype=bool)
    no_path = np.zeros((0, d))
    no_cells = np.zeros((0, d), dtype=np.int64)

    def result(
        status: Status,
        expanded: int,
        path: FloatArray = no_path,
        cells: IntArray = no_cells,
        length: float = 0.0,
    ) -> BFPResult:
        said = STATUS_WORDS[status]
        stats = SolverStats("bfp", said, expanded, time.perf_counter() - started)
        return BFPResult(status, path, cells, visited, expanded, length, stats)

    if not grid.is_free(s_idx):
        return result(Status.START_IN_COLLISION, 0)
    if not grid.is_free(g_idx):
        return result(Status.GOAL_IN_COLLISION, 0)
    potential = potential_field(
        grid, grid.center(g_idx), proximity_weight=proximity_weight, proximity_range=proximity_range
    )
    counter = itertools.count()
    parent: dict[tuple[int, ...], tuple[int, ...] | None] = {s_idx: None}
    visited[s_idx] = True
    open_heap: list[tuple[float, int, tuple[int, ...]]] = [(float(potential[s_idx]), 0, s_idx)]
    expanded = 0
    while open_heap:
        if expanded >= bound:
            return result(Status.LIMIT, expanded)
        _, _, cell = heapq.heappop(open_heap)
        expanded += 1
        if cell == g_idx:
            chain: list[tuple[int, ...]] = []
            node: tuple[int, ...] | None = cell
            while node is not None:
                chain.append(node)
                node = parent[node]
            chain.reverse()
            _check_cells(grid, chain, s_idx, g_idx)
            cells = np.array(chain, dtype=np.int64).reshape(-1, d)
            path = np.array([grid.center(c) for c in chain]).reshape(-1, d)
            periods = [
                float(grid.upper[k] - grid.lower[k]) if grid.periodic[k] else None for k in range(d)
            ]
            steps = wrapped_difference(path[1:], path[:-1], periods)
            length = float(np.linalg.norm(steps, axis=1).sum())
            return result(Status.FOUND, expanded, path, cells, length)
        for nb in grid.neighbors(cell):
            if not visited[nb] and not grid.occupied[nb]:
                visited[nb] = True
                parent[nb] = cell
                heapq.heappush(open_heap, (float(potential[nb]), next(counter), nb))
    return result(Status.NO_PATH, expanded)


def _check_cells(
    grid: OccupancyGrid,
    chain: list[tuple[int, ...]],
    start: tuple[int, ...],
    goal: tuple[int, ...],
) -> None:
    """Re-check a BFP path on the grid itself: start to goal through free face neighbours."""
    ok = bool(chain) and chain[0] == start and chain[-1] == goal
    ok = ok and all(grid.is_free(c) for c in chain)
    ok = ok and all(b in set(grid.neighbors(a)) for a, b in itertools.pairwise(chain))
    if not ok:
        raise CertificateError("BFP path fails its re-check on the grid")
