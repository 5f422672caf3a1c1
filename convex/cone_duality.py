"""Edges and faces of polyhedral convex cones and supplementary cones (Mason 2001, 5.2).

Mason (2001), section 5.2, represents a polyhedral convex cone two ways: by its
edges, ``V = pos({e_i})`` (eq. 5.25), and by its faces, ``V = ∩ half(n_j)``
with ``half(n) = {v : n . v >= 0}`` (eq. 5.29-5.30). Treating one set as the
other gives the supplementary cone (def. 5.3, eq. 5.31-5.32):

    ``supp(pos({e_i})) = pos({n_j}) = ∩ half(e_i)``.

Conventions
-----------
Every cone ``C`` splits as ``C = L ⊕ C'``: ``L = C ∩ -C`` is the *lineality
space* (the largest linear subspace in ``C``; ``C`` is *pointed* when ``L =
{0}``) and ``C' = C ∩ L^⊥`` is a pointed cone of dimension ``m = r - l``
inside ``W = lin(C) ∩ L^⊥``, where ``r = dim lin(C)`` and ``l = dim L``. The
results below describe degenerate cones exactly as follows.

Faces (:class:`ConeFaces`), ``C = {x : N x >= 0}`` with the rows of ``N``:

* first the ``facet_count`` unit normals of the facets of ``C'`` inside ``W``
  (each orthogonal to ``L`` and to the orthogonal complement of ``lin(C)``);
  ``m = 0`` gives none and ``m = 1`` gives one, the direction of the ray
  ``C'`` itself (e.g. the inward normal of a half-space);
* then, for each vector ``u_j`` of an orthonormal basis of ``lin(C)^⊥``, the
  pair ``u_j, -u_j`` (in that order), which together say ``u_j . x = 0``.

So ``R^d`` has no faces, ``{0}`` (no generators, or only zero ones) has the
``2 d`` normals ``±e_j`` and a ray in ``R^d`` has ``1 + 2 (d - 1)``.

Edges (:class:`ConeEdges`), ``C = pos(E)`` with the rows of ``E``:

* first the ``edge_count`` unit extreme rays of ``C'`` (for a pointed cone,
  the edges of ``C`` without redundant or repeated generators);
* then, for each vector ``b_j`` of an orthonormal basis of ``L``, the pair
  ``b_j, -b_j``.

So ``{0}`` has no edges, ``R^d`` has the ``2 d`` edges ``±e_j`` and a
half-space has ``1 + 2 (d - 1)``. The two descriptions are exchanged by
duality: the faces of ``pos(G)`` are the edges of ``supp(pos(G))``.

Orthonormal bases of subspaces (lineality spaces, spans, complements) are made
canonical: Gram-Schmidt of the projections of ``e_1, ..., e_d`` taken in order
of decreasing residual and returned in coordinate order, each with a positive
pivot entry; a subspace spanned by coordinate axes gets those axes.
The numerical method (lineality by Gordan's alternative, facets by sorting
angles or Qhull, a NumPy re-check) and the meaning of ``atol`` are described
in :mod:`mechmanip.convex.face_enumeration`.

Every function takes the rows of a cone description or a
:class:`~mechmanip.convex.polyhedral.PolyhedralCone`, and every result gives
one back through its ``cone`` property.

Examples
--------
>>> import numpy as np
>>> from mechmanip.convex.cone_duality import cone_faces, supplementary_cone
>>> quadrant = [[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
>>> cone_faces(quadrant).normals
array([[1., 0.],
       [0., 1.]])
>>> half_plane = [[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0]]
>>> supplementary_cone(half_plane).edges
array([[0., 1.]])
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.convex.face_enumeration import (
    FaceData,
    enumerate_faces,
    orthogonal_complement,
    signed_pairs,
)
from mechmanip.convex.polyhedral import PolyhedralCone, cone_rows
from mechmanip.errors import ShapeError
from mechmanip.tolerances import CERTIFICATE_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_positive, frozen_copy

__all__ = ["ConeEdges", "ConeFaces", "cone_edges", "cone_faces", "supplementary_cone"]


def _freeze_rows(obj: object, names: Sequence[str]) -> None:
    for name in names:
        value = np.asarray(getattr(obj, name), dtype=np.float64)
        if value.ndim != 2:
            raise ShapeError(f"Expected {name} as a 2-d array of rows, got shape {value.shape}")
        object.__setattr__(obj, name, frozen_copy(value))


@dataclass(frozen=True, slots=True, eq=False)
class ConeFaces(ArrayValue):
    """The face normals of a cone ``pos(G) = {x : N x >= 0}`` (Mason 2001, eq. 5.29-5.30).

    Attributes
    ----------
    normals : numpy.ndarray, shape (p, d)
        Unit inward normals ``N``: first the ``facet_count`` facet normals,
        then a pair ``u, -u`` per basis vector ``u`` of ``lin(G)^⊥`` (see the
        module conventions). Empty (``(0, d)``) when ``pos(G) = R^d``.
    facet_count : int
        Number of proper facet normals at the start of ``normals``.
    lineality : numpy.ndarray, shape (l, d)
        Canonical orthonormal basis of the lineality space ``pos(G) ∩ -pos(G)``.
    span : numpy.ndarray, shape (r, d)
        Canonical orthonormal basis of the linear span ``lin(G)``.

    Examples
    --------
    A wedge in the plane ``z = 0`` of ``R^3``:

    >>> f = cone_faces([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    >>> f.normals
    array([[ 1.,  0.,  0.],
           [ 0.,  1.,  0.],
           [ 0.,  0.,  1.],
           [ 0.,  0., -1.]])
    >>> f.facet_count, f.dimension, f.pointed, f.full_space
    (2, 2, True, False)
    """

    normals: FloatArray
    facet_count: int
    lineality: FloatArray
    span: FloatArray

    def __post_init__(self) -> None:
        _freeze_rows(self, ("normals", "lineality", "span"))

    @property
    def ambient(self) -> int:
        """Dimension ``d`` of the space the cone lives in."""
        return int(self.normals.shape[1])

    @property
    def dimension(self) -> int:
        """Dimension ``r`` of the cone (of its linear span)."""
        return int(self.span.shape[0])

    @property
    def pointed(self) -> bool:
        """Whether the cone contains no line (``{0}`` and rays are pointed)."""
        return int(self.lineality.shape[0]) == 0

    @property
    def full_space(self) -> bool:
        """Whether the cone is all of ``R^d`` (it then has no faces, theorem 5.5)."""
        return int(self.lineality.shape[0]) == self.ambient

    @property
    def facets(self) -> FloatArray:
        """The proper facet normals, ``normals[:facet_count]``."""
        return self.normals[: self.facet_count]

    @property
    def cone(self) -> PolyhedralCone:
        """The cone ``{x : normals x >= 0}`` as a value (face normals only).

        Examples
        --------
        >>> cone_faces([[1.0, 0.0], [0.0, 1.0]]).cone.normals
        array([[1., 0.],
               [0., 1.]])
        """
        return PolyhedralCone(None, self.normals)


@dataclass(frozen=True, slots=True, eq=False)
class ConeEdges(ArrayValue):
    """Irredundant generators of a cone ``C = pos(E)`` (Mason 2001, eq. 5.25, def. 5.3).

    Attributes
    ----------
    edges : numpy.ndarray, shape (p, d)
        Unit generators ``E``: first the ``edge_count`` extreme rays of the
        pointed part, then a pair ``b, -b`` per basis vector ``b`` of the
        lineality space (see the module conventions). Empty (``(0, d)``) when
        ``C = {0}``.
    edge_count : int
        Number of extreme rays at the start of ``edges``.
    lineality : numpy.ndarray, shape (l, d)
        Canonical orthonormal basis of ``C ∩ -C``.
    span : numpy.ndarray, shape (r, d)
        Canonical orthonormal basis of the linear span of ``C``.

    Examples
    --------
    >>> e = cone_edges([[1.0, 0.0], [0.0, 1.0]])  # x >= 0, y >= 0
    >>> e.edges
    array([[1., 0.],
           [0., 1.]])
    >>> e.edge_count, e.pointed, e.is_origin
    (2, True, False)
    """

    edges: FloatArray
    edge_count: int
    lineality: FloatArray
    span: FloatArray

    def __post_init__(self) -> None:
        _freeze_rows(self, ("edges", "lineality", "span"))

    @property
    def ambient(self) -> int:
        """Dimension ``d`` of the space the cone lives in."""
        return int(self.edges.shape[1])

    @property
    def dimension(self) -> int:
        """Dimension ``r`` of the cone (of its linear span)."""
        return int(self.span.shape[0])

    @property
    def pointed(self) -> bool:
        """Whether the cone contains no line."""
        return int(self.lineality.shape[0]) == 0

    @property
    def is_origin(self) -> bool:
        """Whether the cone is ``{0}`` (it then has no edges)."""
        return self.dimension == 0

    @property
    def full_space(self) -> bool:
        """Whether the cone is all of ``R^d``."""
        return int(self.lineality.shape[0]) == self.ambient

    @property
    def extreme_rays(self) -> FloatArray:
        """The extreme rays of the pointed part, ``edges[:edge_count]``."""
        return self.edges[: self.edge_count]

    @property
    def cone(self) -> PolyhedralCone:
        """The cone ``pos(edges)`` as a value (generators only).

        Examples
        --------
        >>> cone_edges([[1.0, 0.0], [0.0, 1.0]]).cone.generators
        array([[1., 0.],
               [0., 1.]])
        """
        return PolyhedralCone(self.edges, None)


def _faces_result(data: FaceData) -> ConeFaces:
    normals = np.vstack((data.facets, signed_pairs(data.complement)))
    return ConeFaces(normals, int(data.facets.shape[0]), data.lineality, data.span)


def _edges_result(data: FaceData, d: int) -> ConeEdges:
    """The cone {x : N x >= 0} = supp(pos(N)) from the faces of pos(N)."""
    edges = np.vstack((data.facets, signed_pairs(data.complement)))
    span = orthogonal_complement(data.lineality, d)
    return ConeEdges(edges, int(data.facets.shape[0]), data.complement, span)


def _generators(value: ArrayLike | PolyhedralCone, atol: float) -> FloatArray:
    """Generator rows of a cone value (its edges, when it is given by faces only)."""
    if not isinstance(value, PolyhedralCone):
        return cone_rows(value, name="generators")
    if value.generators is not None:
        return value.generators
    assert value.normals is not None
    d = int(value.normals.shape[1])
    return _edges_result(enumerate_faces(value.normals, atol), d).edges


def _normals(value: ArrayLike | PolyhedralCone, atol: float) -> FloatArray:
    """Face-normal rows of a cone value (its faces, when it is given by generators only)."""
    if not isinstance(value, PolyhedralCone):
        return cone_rows(value, name="normals")
    if value.normals is not None:
        return value.normals
    assert value.generators is not None
    return _faces_result(enumerate_faces(value.generators, atol)).normals


def cone_faces(
    generators: ArrayLike | PolyhedralCone, *, atol: float = CERTIFICATE_ATOL
) -> ConeFaces:
    """Inward face normals ``N`` with ``pos(G) = ∩ half(n_j) = {x : N x >= 0}`` (eq. 5.29-5.30).

    Handles repeated and redundant generators, ``k < d``, lower-dimensional
    and non-pointed cones, ``{0}`` and ``R^d``; the exact form of the answer
    for each is given in the module conventions (facets of the pointed part,
    then ``±`` pairs for the complement of the span).

    Parameters
    ----------
    generators : array_like, shape (k, d), or PolyhedralCone
        Rows are the generators; ``k = 0`` (shape ``(0, d)``) is ``pos({}) = {0}``.
        Zero rows are ignored; only directions matter. A cone value given by
        its face normals only is first turned into its edges.
    atol : float
        The one tolerance of every decision, on generators scaled to unit
        length (see the module notes): default
        :data:`~mechmanip.tolerances.CERTIFICATE_ATOL`.

    Returns
    -------
    ConeFaces

    Raises
    ------
    ShapeError, NonFiniteError, ValidationError
        For a malformed generator array or tolerance.
    SolverError
        If HiGHS or Qhull fails; :class:`~mechmanip.errors.CertificateError`
        if the faces fail their NumPy re-check (for cones degenerate at the
        scale of ``atol``).

    References
    ----------
    Mason 2001, section 5.2, eq. 5.25 and 5.29-5.30; theorem 5.5.

    Examples
    --------
    The first octant, with a redundant generator inside:

    >>> import numpy as np
    >>> f = cone_faces([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]])
    >>> np.round(f.normals, 12) + 0.0
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])

    A half-plane has one face and a line of lineality; the plane has none:

    >>> h = cone_faces([[1, 0], [0, 1], [-1, 0]])
    >>> h.normals, h.lineality
    (array([[0., 1.]]), array([[1., 0.]]))
    >>> cone_faces([[1, 0], [0, 1], [-1, -1]]).full_space
    True
    """
    atol = as_positive(atol, name="atol")
    return _faces_result(enumerate_faces(_generators(generators, atol), atol))


def cone_edges(normals: ArrayLike | PolyhedralCone, *, atol: float = CERTIFICATE_ATOL) -> ConeEdges:
    """Irredundant edges of the cone ``{x : N x >= 0} = ∩ half(n_j)`` given its face normals.

    By duality ``∩ half(n_j) = supp(pos(N))`` (def. 5.3), whose generators are
    the face normals of ``pos(N)``: this is :func:`cone_faces` of ``N`` read
    the other way round. The cone ``{0}`` has no edges; a non-pointed cone is
    given by the extreme rays of its pointed part followed by ``±`` pairs
    spanning its lineality space (module conventions).

    Parameters
    ----------
    normals : array_like, shape (q, d), or PolyhedralCone
        Rows are inward face normals (redundant and repeated ones allowed);
        ``q = 0`` gives ``R^d``. A cone value given by its generators only
        gives its irredundant edges (its faces are found first).
    atol : float
        As in :func:`cone_faces`.

    Returns
    -------
    ConeEdges

    Raises
    ------
    ShapeError, NonFiniteError, ValidationError, SolverError
        As in :func:`cone_faces`.

    References
    ----------
    Mason 2001, section 5.2, eq. 5.30-5.32.

    Examples
    --------
    The cone ``x >= 0, y >= 0, z >= x + y``, i.e. ``N x >= 0`` with three rows:

    >>> import numpy as np
    >>> e = cone_edges([[1, 0, 0], [0, 1, 0], [-1, -1, 1]])
    >>> np.round(e.edges, 12) + 0.0
    array([[0.70710678, 0.        , 0.70710678],
           [0.        , 0.70710678, 0.70710678],
           [0.        , 0.        , 1.        ]])
    >>> cone_edges([[1.0, 0.0], [-1.0, 0.0]]).edges  # the line x = 0
    array([[ 0.,  1.],
           [ 0., -1.]])
    """
    atol = as_positive(atol, name="atol")
    n = _normals(normals, atol)
    return _edges_result(enumerate_faces(n, atol), int(n.shape[1]))


def supplementary_cone(
    generators: ArrayLike | PolyhedralCone, *, atol: float = CERTIFICATE_ATOL
) -> ConeEdges:
    """Generators of the supplementary cone ``supp(pos(G)) = ∩ half(g_i)`` (def. 5.3).

    ``supp(pos(G))`` is the positive span of the face normals of ``pos(G)``
    (eq. 5.32): the vectors with a non-negative dot product with every
    generator. ``supp(R^d) = {0}`` (no edges, ``is_origin``), ``supp({0}) =
    R^d``, the supplementary cone of a half-space is a ray, and ``supp(supp(V))
    = V`` for every polyhedral cone ``V``.

    Parameters
    ----------
    generators : array_like, shape (k, d), or PolyhedralCone
        Rows generate ``V = pos(G)``; ``k = 0`` is ``V = {0}``. For a cone
        value, ``supp(V)`` is :meth:`PolyhedralCone.supplementary` (the two
        descriptions exchanged), whose edges are returned.
    atol : float
        As in :func:`cone_faces`.

    Returns
    -------
    ConeEdges
        The edges of ``supp(V)`` in the module conventions.

    Raises
    ------
    ShapeError, NonFiniteError, ValidationError, SolverError
        As in :func:`cone_faces`.

    References
    ----------
    Mason 2001, def. 5.3, eq. 5.31-5.32, figure 5.6.

    Examples
    --------
    A 90-degree wedge about the x axis and its supplementary cone:

    >>> import numpy as np
    >>> s = supplementary_cone([[1.0, 1.0], [1.0, -1.0]])
    >>> np.round(s.edges * np.sqrt(2), 12) + 0.0
    array([[ 1.,  1.],
           [ 1., -1.]])
    >>> supplementary_cone([[1, 0], [0, 1], [-1, -1]]).is_origin
    True
    """
    if isinstance(generators, PolyhedralCone):
        return cone_edges(generators.supplementary(), atol=atol)
    g = cone_rows(generators, name="generators")
    atol = as_positive(atol, name="atol")
    return _edges_result(enumerate_faces(g, atol), int(g.shape[1]))
