"""The polyhedral convex cone as one value (Mason 2001, section 5.2).

A polyhedral convex cone has two descriptions: by its edges (generators),
``V = pos({e_i})`` (eq. 5.25), and by its faces, ``V = ∩ half(n_j) = {x : N x
>= 0}`` (eq. 5.29-5.30). :class:`PolyhedralCone` holds either or both; the
routines of :mod:`mechmanip.convex.cones` (membership, the full-space test of
theorem 5.5) and :mod:`mechmanip.convex.duality` (faces, edges, supplementary
cones) take it, as well as a plain array of rows.

Treating one description as the other gives the supplementary cone (def. 5.3,
eq. 5.31-5.32): ``supp(pos(G)) = {x : G x >= 0}`` and ``supp({x : N x >= 0}) =
pos(N)``, so :meth:`PolyhedralCone.supplementary` just exchanges the two sets
of rows, exactly.

Examples
--------
>>> from mechmanip.convex.polyhedral import PolyhedralCone
>>> quadrant = PolyhedralCone.from_generators([[1.0, 0.0], [0.0, 1.0]])
>>> quadrant.ambient, quadrant.normals is None
(2, True)
>>> quadrant.supplementary().normals
array([[1., 0.],
       [0., 1.]])
"""

from __future__ import annotations

from dataclasses import dataclass

from mechmanip._values import ArrayValue
from mechmanip.errors import ShapeError, ValidationError
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, frozen_copy

__all__ = ["PolyhedralCone", "cone_rows"]


def cone_rows(value: ArrayLike, *, name: str = "generators") -> FloatArray:
    """Validate rows of a cone description as a finite ``(k, d)`` array with ``d >= 1``.

    ``k = 0`` is allowed (``pos({}) = {0}``; no faces is ``R^d``).

    Raises
    ------
    ShapeError, NonFiniteError
        For an array that is not 2-d, has no columns, or holds NaN or inf.

    Examples
    --------
    >>> cone_rows([[1, 0], [0, 1]]).shape
    (2, 2)
    >>> import numpy as np
    >>> cone_rows(np.zeros((0, 3))).shape
    (0, 3)
    """
    rows = as_finite_array(value, name=name, shape=(None, None))
    if rows.shape[1] == 0:
        raise ShapeError(
            f"Expected {name} with at least one column (d >= 1), got shape {rows.shape}"
        )
    return rows


@dataclass(frozen=True, slots=True, eq=False)
class PolyhedralCone(ArrayValue):
    """A polyhedral convex cone by its generators, its face normals, or both (section 5.2).

    ``pos(generators) = {x : normals x >= 0}`` when both are given (as returned
    by :func:`mechmanip.convex.duality.cone_faces` or
    :func:`~mechmanip.convex.duality.cone_edges`, whose results give this value
    through their ``cone`` property); a single description is exact on its own.

    Attributes
    ----------
    generators : numpy.ndarray, shape (k, d), or None
        Rows ``g_i`` with the cone ``pos({g_i})`` (``k = 0``: the origin).
    normals : numpy.ndarray, shape (q, d), or None
        Inward face normals ``n_j`` with the cone ``{x : n_j . x >= 0}``
        (``q = 0``: all of ``R^d``).

    Raises
    ------
    ValidationError
        When neither description is given.
    ShapeError
        For malformed rows, or generators and normals of different dimensions.

    Examples
    --------
    >>> half_plane = PolyhedralCone.from_normals([[0.0, 1.0]])
    >>> half_plane.supplementary().generators
    array([[0., 1.]])
    """

    generators: FloatArray | None
    normals: FloatArray | None = None

    def __post_init__(self) -> None:
        if self.generators is None and self.normals is None:
            raise ValidationError("Expected generators or face normals of a cone, got neither")
        dims = set()
        for name in ("generators", "normals"):
            value = getattr(self, name)
            if value is not None:
                rows = cone_rows(value, name=name)
                dims.add(int(rows.shape[1]))
                object.__setattr__(self, name, frozen_copy(rows))
        if len(dims) > 1:
            raise ShapeError(
                f"Expected generators and normals of one dimension, got dimensions {sorted(dims)}"
            )

    @classmethod
    def from_generators(cls, generators: ArrayLike) -> PolyhedralCone:
        """The cone ``pos(G)`` of the rows of ``generators`` (eq. 5.25).

        Examples
        --------
        >>> PolyhedralCone.from_generators([[1, 0, 0]]).ambient
        3
        """
        return cls(cone_rows(generators, name="generators"), None)

    @classmethod
    def from_normals(cls, normals: ArrayLike) -> PolyhedralCone:
        """The cone ``{x : N x >= 0}`` of the inward face normals ``N`` (eq. 5.29-5.30).

        Examples
        --------
        >>> PolyhedralCone.from_normals([[1.0, 0.0]]).generators is None
        True
        """
        return cls(None, cone_rows(normals, name="normals"))

    @property
    def ambient(self) -> int:
        """Dimension ``d`` of the space the cone lives in.

        Examples
        --------
        >>> import numpy as np
        >>> PolyhedralCone.from_normals(np.zeros((0, 6))).ambient
        6
        """
        rows = self.generators if self.generators is not None else self.normals
        assert rows is not None  # checked at construction
        return int(rows.shape[1])

    def supplementary(self) -> PolyhedralCone:
        """The supplementary cone (def. 5.3): the two descriptions exchanged, exactly.

        ``supp(pos(G)) = {x : G x >= 0}`` and ``supp({x : N x >= 0}) = pos(N)``
        (eq. 5.31-5.32); ``supp(supp(V)) = V``.

        Examples
        --------
        >>> wedge = PolyhedralCone.from_generators([[1.0, 1.0], [1.0, -1.0]])
        >>> wedge.supplementary().supplementary() == wedge
        True
        """
        return PolyhedralCone(self.normals, self.generators)
