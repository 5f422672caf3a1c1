"""Visibility-graph shortest paths among polygons (Mason 2001, section 4.1, figure 4.1).

The graph's vertices are the start, the goal and the obstacle vertices; two
vertices are joined when the segment between them does not enter an
obstacle's interior. The shortest path from start to goal in this graph is
the shortest path in the plane that avoids the obstacles' interiors; it runs
along obstacle edges and through obstacle vertices, so it *touches* the
obstacles (the semi-free paths of the classical construction). For a
translating polygon the same construction is applied to its C-space
obstacles (:func:`mechmanip.planning.cspace.cspace_obstacle_union`).

Overlapping obstacles are united first (shapely), so vertices buried inside
another obstacle never enter the graph.

Examples
--------
>>> from mechmanip.planning.visibility import visibility_shortest_path
>>> r = visibility_shortest_path([[[1, -1], [2, -1], [2, 1], [1, 1]]], [0, 0], [3, 0.5])
>>> r.holds, r.path.tolist(), round(r.length, 6)
(True, [[0.0, 0.0], [1.0, 1.0], [2.0, 1.0], [3.0, 0.5]], 3.532248)
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import shapely

from mechmanip._values import ArrayValue
from mechmanip.planning.bfp import NOT_RUN, STATUS_WORDS
from mechmanip.planning.cobstacles import Geometry, cspace_obstacle_union, obstacle_geometry
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.typing import ArrayLike, FloatArray, IntArray
from mechmanip.validation import as_vector

__all__ = [
    "VisibilityGraph",
    "VisibilityPath",
    "translating_polygon_path",
    "visibility_graph",
    "visibility_shortest_path",
]

_INTERIOR_CROSSING = "T********"  # DE-9IM: the segment's interior meets the region's interior


@dataclass(frozen=True, slots=True, eq=False)
class VisibilityGraph(ArrayValue):
    """The visibility graph of a point among polygons.

    Attributes
    ----------
    nodes : numpy.ndarray, shape (n, 2)
        Node 0 is the start, node 1 the goal, the others obstacle vertices.
    edges : numpy.ndarray of int, shape (m, 2)
        Pairs ``i < j`` of mutually visible nodes.
    lengths : numpy.ndarray, shape (m,)
        Euclidean edge lengths.

    Examples
    --------
    >>> g = visibility_graph([[[1, -1], [2, -1], [2, 1], [1, 1]]], [0, 0], [3, 0])
    >>> len(g.nodes), len(g.edges)  # 4 box edges, start and goal each see 2 corners
    (6, 8)
    """

    nodes: FloatArray
    edges: IntArray
    lengths: FloatArray

    def __post_init__(self) -> None:
        self._freeze_arrays()


@dataclass(frozen=True, slots=True, eq=False)
class VisibilityPath(Decision, ArrayValue):
    """A shortest visibility-graph path, or why there is none (a result ``Decision``).

    Attributes
    ----------
    status : Status
        ``FOUND`` (``HOLDS``), ``NO_PATH`` (``FAILS``), ``START_IN_COLLISION``
        or ``GOAL_IN_COLLISION``.
    path : numpy.ndarray, shape (k, 2)
        The certificate: from start to goal (empty unless FOUND; one row when
        start = goal).
    length : float
        Path length (``inf`` unless FOUND).
    graph : VisibilityGraph
        The graph searched (empty of edges when a query point collides).
    stats : SolverStats
        ``solver="dijkstra"``, its status word, iterations = graph nodes settled
        (0 when no search ran) and seconds (the graph's construction included).

    Examples
    --------
    >>> r = visibility_shortest_path([[[1, -1], [2, -1], [2, 1], [1, 1]]], [1.5, 0], [3, 0])
    >>> r.status is Status.START_IN_COLLISION, r.holds, r.length
    (True, False, inf)
    """

    status: Status
    path: FloatArray
    length: float
    graph: VisibilityGraph
    stats: SolverStats = NOT_RUN

    def __post_init__(self) -> None:
        if not isinstance(self.status, Status):
            raise TypeError(f"Expected status as a Status, got {self.status!r}")
        self._freeze_arrays()

    @property
    def found(self) -> bool:
        """Deprecated: use :attr:`holds` (whether a path was found)."""
        return self._deprecated_holds("found")


def _vertices(region: Geometry) -> FloatArray:
    rings = []
    polys = getattr(region, "geoms", [region]) if not region.is_empty else []
    for poly in polys:
        if poly.geom_type != "Polygon":
            continue
        for ring in [poly.exterior, *poly.interiors]:
            rings.append(np.asarray(ring.coords, dtype=np.float64)[:-1])
    if not rings:
        return np.zeros((0, 2))
    return np.unique(np.vstack(rings), axis=0)


def _region(obstacles: ArrayLike | Sequence[ArrayLike] | Geometry) -> Geometry:
    if isinstance(obstacles, Sequence) and len(obstacles) == 0:
        return shapely.GeometryCollection()
    return obstacle_geometry(obstacles)


def visibility_graph(
    obstacles: ArrayLike | Sequence[ArrayLike] | Geometry, start: ArrayLike, goal: ArrayLike
) -> VisibilityGraph:
    """Build the visibility graph of a point robot among polygons (figure 4.1).

    Parameters
    ----------
    obstacles : polygon, sequence of polygons, or shapely geometry
        Obstacles (closed; united when they overlap). May be empty.
    start, goal : array_like, shape (2,)
        Query points.

    Returns
    -------
    VisibilityGraph
        All ``n (n - 1) / 2`` candidate segments are tested (``n`` nodes), so
        the construction is bounded by ``O(n^2)`` shapely predicates.

    References
    ----------
    Mason 2001, section 4.1, example 1, figure 4.1.

    Examples
    --------
    >>> visibility_graph([], [0, 0], [1, 0]).edges
    array([[0, 1]])
    """
    q0 = as_vector(start, 2, name="start")
    q1 = as_vector(goal, 2, name="goal")
    region = _region(obstacles)
    verts = _vertices(region)
    nodes = np.vstack([q0, q1, verts]) if verts.size else np.vstack([q0, q1])
    n = nodes.shape[0]
    i, j = np.triu_indices(n, k=1)
    if i.size == 0:
        return VisibilityGraph(nodes, np.zeros((0, 2), np.int64), np.zeros(0))
    segments = shapely.linestrings(np.stack([nodes[i], nodes[j]], axis=1))
    if region.is_empty:
        blocked = np.zeros(i.shape, dtype=bool)
    else:
        shapely.prepare(region)
        blocked = np.asarray(shapely.relate_pattern(segments, region, _INTERIOR_CROSSING), bool)
    keep = ~blocked
    edges = np.stack([i[keep], j[keep]], axis=1).astype(np.int64)
    lengths = np.linalg.norm(nodes[edges[:, 1]] - nodes[edges[:, 0]], axis=1)
    return VisibilityGraph(nodes, edges, lengths)


def _dijkstra(graph: VisibilityGraph) -> tuple[list[int], float, int]:
    """Shortest path from node 0 to node 1: (chain, length, nodes settled)."""
    n = graph.nodes.shape[0]
    adj: list[list[tuple[int, float]]] = [[] for _ in range(n)]
    for (a, b), w in zip(graph.edges.tolist(), graph.lengths.tolist(), strict=True):
        adj[a].append((b, w))
        adj[b].append((a, w))
    dist = [np.inf] * n
    prev = [-1] * n
    dist[0] = 0.0
    heap = [(0.0, 0)]
    settled = 0
    while heap:
        d, u = heapq.heappop(heap)
        if d > dist[u]:
            continue
        settled += 1
        if u == 1:
            break
        for v, w in adj[u]:
            if d + w < dist[v]:
                dist[v] = d + w
                prev[v] = u
                heapq.heappush(heap, (d + w, v))
    if not np.isfinite(dist[1]):
        return [], float("inf"), settled
    chain = [1]
    while chain[-1] != 0:
        chain.append(prev[chain[-1]])
    return chain[::-1], float(dist[1]), settled


def visibility_shortest_path(
    obstacles: ArrayLike | Sequence[ArrayLike] | Geometry, start: ArrayLike, goal: ArrayLike
) -> VisibilityPath:
    """Shortest path of a point among polygons by searching the visibility graph.

    A query point strictly inside an obstacle is reported as
    ``START_IN_COLLISION`` / ``GOAL_IN_COLLISION`` (a point on a boundary is
    allowed: the paths touch obstacles). ``NO_PATH`` means the start and goal
    lie in different components of the free plane (e.g. the goal is enclosed).

    Parameters
    ----------
    obstacles : polygon, sequence of polygons, or shapely geometry
    start, goal : array_like, shape (2,)

    Returns
    -------
    VisibilityPath

    References
    ----------
    Mason 2001, section 4.1, figure 4.1.

    Examples
    --------
    >>> ring = [[[0, 0], [4, 0], [4, 4], [0, 4]], [[1, 1], [1, 3], [3, 3], [3, 1]]]
    >>> import shapely
    >>> donut = shapely.Polygon(ring[0], [ring[1]])
    >>> visibility_shortest_path(donut, [2, 2], [5, 5]).status is Status.NO_PATH
    True
    """
    started = time.perf_counter()

    def stats(status: Status, iterations: int = 0) -> SolverStats:
        return SolverStats(
            "dijkstra", STATUS_WORDS[status], iterations, time.perf_counter() - started
        )

    q0 = as_vector(start, 2, name="start")
    q1 = as_vector(goal, 2, name="goal")
    region = _region(obstacles)
    for q, status in ((q0, Status.START_IN_COLLISION), (q1, Status.GOAL_IN_COLLISION)):
        if not region.is_empty and region.contains(shapely.Point(q)):  # interior only
            empty = VisibilityGraph(np.vstack([q0, q1]), np.zeros((0, 2), np.int64), np.zeros(0))
            return VisibilityPath(status, np.zeros((0, 2)), float("inf"), empty, stats(status))
    graph = visibility_graph(region, q0, q1)
    if np.array_equal(q0, q1):
        found = stats(Status.FOUND)
        return VisibilityPath(Status.FOUND, q0[None, :].copy(), 0.0, graph, found)
    chain, length, settled = _dijkstra(graph)
    if not chain:
        none = stats(Status.NO_PATH, settled)
        return VisibilityPath(Status.NO_PATH, np.zeros((0, 2)), float("inf"), graph, none)
    path = graph.nodes[chain].copy()
    return VisibilityPath(Status.FOUND, path, length, graph, stats(Status.FOUND, settled))


def translating_polygon_path(
    robot: ArrayLike,
    obstacles: ArrayLike | Sequence[ArrayLike],
    start: ArrayLike,
    goal: ArrayLike,
) -> VisibilityPath:
    """Shortest path of a translating polygon's reference point, via its C-space obstacles.

    The obstacles are transformed by
    :func:`~mechmanip.planning.cspace.cspace_obstacle_union` (eq. 4.4,
    exercise 4.3) and the point problem is solved by
    :func:`visibility_shortest_path` (figure 4.3).

    Parameters
    ----------
    robot : array_like, shape (n, 2)
        Simple robot polygon relative to its reference point.
    obstacles : polygon or sequence of polygons
        Simple obstacle polygons.
    start, goal : array_like, shape (2,)
        Reference-point positions.

    Returns
    -------
    VisibilityPath
        Path of the reference point; the placed robot touches but never
        overlaps an obstacle along it.

    References
    ----------
    Mason 2001, section 4.1, example 3, figure 4.3.

    Examples
    --------
    >>> square = [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
    >>> wall = [[2, -1], [3, -1], [3, 1], [2, 1]]
    >>> r = translating_polygon_path(square, [wall], [0, 0], [5, 0.5])
    >>> r.path.tolist(), round(r.length, 6)
    ([[0.0, 0.0], [1.5, 1.5], [3.5, 1.5], [5.0, 0.5]], 5.924096)
    """
    return visibility_shortest_path(cspace_obstacle_union(robot, obstacles), start, goal)
