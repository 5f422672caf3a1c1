"""Edges and faces of polyhedral convex cones, supplementary cones and twist cones.

A facade over the modules that hold them: :mod:`mechmanip.convex.polyhedral`
(the cone value :class:`PolyhedralCone`), :mod:`mechmanip.convex.cone_duality`
(faces, edges, supplementary cones: section 5.2),
:mod:`mechmanip.convex.face_enumeration` (the numerical method and its
tolerance) and :mod:`mechmanip.convex.twist_cones` (section 5.4). Every name
keeps working from here.

Mason (2001), section 5.2, represents a polyhedral convex cone two ways: by its
edges, ``V = pos({e_i})`` (eq. 5.25), and by its faces, ``V = ∩ half(n_j)``
with ``half(n) = {v : n . v >= 0}`` (eq. 5.29-5.30). Treating one set as the
other gives the supplementary cone (def. 5.3, eq. 5.31-5.32):

    ``supp(pos({e_i})) = pos({n_j}) = ∩ half(e_i)``.

Section 5.4 applies this in twist space: the first-order feasible twists of a
body with unilateral frictionless contacts are the twists that do non-negative
power with every contact normal wrench (eq. 5.39), the supplementary cone of
the contact wrench cone (with the twist-wrench pairing given by power).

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
Examples
--------
>>> import numpy as np
>>> from mechmanip.convex.duality import cone_faces, supplementary_cone
>>> quadrant = [[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
>>> cone_faces(quadrant).normals
array([[1., 0.],
       [0., 1.]])
>>> half_plane = [[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0]]
>>> supplementary_cone(half_plane).edges
array([[0., 1.]])
"""

from __future__ import annotations

from mechmanip.convex.cone_duality import (
    ConeEdges,
    ConeFaces,
    cone_edges,
    cone_faces,
    supplementary_cone,
)
from mechmanip.convex.polyhedral import PolyhedralCone
from mechmanip.convex.twist_cones import TwistCone, twist_cone
from mechmanip.tolerances import HIGHS_FEASIBILITY_ATOL

__all__ = [
    "HIGHS_TOLERANCE",
    "ConeEdges",
    "ConeFaces",
    "PolyhedralCone",
    "TwistCone",
    "cone_edges",
    "cone_faces",
    "supplementary_cone",
    "twist_cone",
]

#: Primal and dual feasibility tolerance handed to HiGHS
#: (:data:`mechmanip.tolerances.HIGHS_FEASIBILITY_ATOL`).
HIGHS_TOLERANCE: float = HIGHS_FEASIBILITY_ATOL
