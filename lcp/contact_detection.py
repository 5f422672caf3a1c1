"""Which contacts enter a time step, and their Jacobian rows (Stewart and Trinkle 1996).

A step of length ``h`` is posed on the contacts whose gap is below
``activation`` plus the distance the point would travel toward the surface
in the step at its free-flight velocity ``v*`` (so a fast body is caught
before it penetrates). Two kinds of contact are found:

* :func:`halfspace_contacts`: a body's candidate points against the fixed
  half-spaces (the gap of a point ``p`` with surface offset ``r`` is
  ``n . p - c - r``);
* :func:`face_contacts`: one body's points against another body's faces
  (:meth:`mechmanip.RigidBody.faces`); each point takes the face with the
  largest gap among those whose extent it projects onto (the nearest face
  for a convex body).

Each contact contributes rows of the normal Jacobian ``J_n``, of its tangent
basis ``J_t`` and of its friction-pyramid edges ``J_d``
(:func:`jacobian_rows`), collected in :class:`ActiveContacts`.

Examples
--------
A point at the origin of a planar body touching the floor ``y >= 0``:

>>> import numpy as np
>>> from mechmanip.lcp.contact_geometry import HalfSpace, contact_frame
>>> floor = HalfSpace([0.0, 1.0], 0.0)
>>> found = halfspace_contacts(
...     [np.zeros((1, 2))], np.zeros((1, 1, 1)), [0.0], [floor], [contact_frame(floor.normal, 2)],
...     np.zeros(3), np.zeros(3), h=0.01, activation=1e-3, impact_speed=1e-3)
>>> found.keys.tolist(), found.jn.tolist()
([[0, 0, 0]], [[0.0, 1.0, 0.0]])
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.geometry import Faces
from mechmanip.lcp.contact_geometry import ContactFrame, HalfSpace, contact_frame, cross3
from mechmanip.typing import FloatArray

__all__ = ["ActiveContacts", "face_contacts", "halfspace_contacts", "jacobian_rows"]


@dataclass(frozen=True, slots=True, eq=False)
class ActiveContacts(ArrayValue):
    """The active contacts of one step, as arrays (``c`` contacts, ``N`` velocity entries).

    Attributes
    ----------
    keys : numpy.ndarray of int, shape (c, 3)
        ``(body, point, half-space)``; the third column is ``-1 - b`` for a
        point on a face of body ``b``.
    jn : numpy.ndarray, shape (c, N)
        Normal rows (relative normal speed of the contact).
    jt : numpy.ndarray, shape (c, d - 1, N)
        Rows of the tangent bases.
    basis : numpy.ndarray, shape (c, d - 1, d)
        The tangent bases.
    jd : numpy.ndarray, shape (c, k, N)
        Rows of the friction-pyramid edges.
    dirs : numpy.ndarray, shape (c, k, d)
        The pyramid edges.
    mu : numpy.ndarray, shape (c,)
    target : numpy.ndarray, shape (c,)
        ``phi / h`` (gap over step), or ``e u_n-`` at an impact with restitution.

    Examples
    --------
    >>> none = ActiveContacts.concatenate([], 2, 3)
    >>> none.count, none.jd.shape
    (0, (0, 0, 3))
    """

    keys: np.ndarray
    jn: FloatArray
    jt: FloatArray
    basis: FloatArray
    jd: FloatArray
    dirs: FloatArray
    mu: FloatArray
    target: FloatArray

    def __post_init__(self) -> None:
        self._freeze_arrays()

    @property
    def count(self) -> int:
        """Number of contacts ``c``."""
        return int(self.keys.shape[0])

    @classmethod
    def concatenate(cls, parts: Sequence[ActiveContacts], dim: int, size: int) -> ActiveContacts:
        """All contacts of ``parts`` in order (an empty set of ``dim``-D contacts if none).

        Examples
        --------
        >>> ActiveContacts.concatenate([], 3, 6).basis.shape
        (0, 2, 3)
        """
        if len(parts) == 1:
            return parts[0]
        if not parts:
            return cls(
                np.zeros((0, 3), dtype=np.int64), np.zeros((0, size)),
                np.zeros((0, dim - 1, size)), np.zeros((0, dim - 1, dim)),
                np.zeros((0, 0, size)), np.zeros((0, 0, dim)), np.zeros(0), np.zeros(0),
            )  # fmt: skip
        return cls(
            *(
                np.concatenate([getattr(p, name) for p in parts])
                for name in ("keys", "jn", "jt", "basis", "jd", "dirs", "mu", "target")
            )
        )


def jacobian_rows(size: int, index: int, r: FloatArray, directions: FloatArray) -> FloatArray:
    """The speeds of contact points of body ``index`` along given directions, as Jacobian rows.

    Planar bodies have velocity ``(vx, vy, omega)`` of the centre of mass
    (3 entries each), spatial bodies ``(v, omega)`` (6 each, world frame); the
    speed of the point at offset ``r`` from the centre of mass along ``u`` is
    ``u . (v + omega x r)``.

    Parameters
    ----------
    size : int
        Length ``N`` of the stacked velocity of all bodies.
    index : int
        The body whose points these are.
    r : numpy.ndarray, shape (c, d)
        Offsets of the points from the body's centre of mass (world frame).
    directions : numpy.ndarray, shape (m, d)

    Returns
    -------
    numpy.ndarray, shape (c, m, N)

    Examples
    --------
    >>> jacobian_rows(3, 0, np.array([[1.0, 0.0]]), np.array([[0.0, 1.0]]))
    array([[[0., 1., 1.]]])
    """
    dim = directions.shape[1]
    dof = 3 if dim == 2 else 6
    c, m = r.shape[0], directions.shape[0]
    k = index * dof
    rows = np.zeros((c, m, size))
    rows[:, :, k : k + dim] = directions[None, :, :]
    if dim == 2:
        rows[:, :, k + 2] = (
            r[:, None, 0] * directions[None, :, 1] - r[:, None, 1] * directions[None, :, 0]
        )
    else:
        rows[:, :, k + 3 : k + 6] = cross3(r[:, None, :], directions[None, :, :])
    return rows


def halfspace_contacts(
    offsets: Sequence[FloatArray],
    gaps: FloatArray,
    radii: Sequence[float],
    halfspaces: Sequence[HalfSpace],
    frames: Sequence[ContactFrame],
    v: FloatArray,
    v_star: FloatArray,
    *,
    h: float,
    activation: float,
    impact_speed: float,
) -> ActiveContacts:
    """The contacts of every body's points with the fixed half-spaces that enter this step.

    Parameters
    ----------
    offsets : sequence of numpy.ndarray, shape (k_i, d)
        Per body, its candidate points' offsets from its centre of mass (world frame).
    gaps : numpy.ndarray, shape (bodies, k, half-spaces)
        Gaps ``n . p - c - radius`` (``inf`` past each body's ``k_i`` points).
    radii : sequence of float
        Per body, the surface offset beyond its points.
    halfspaces : sequence of HalfSpace
    frames : sequence of ContactFrame
        Per half-space, :func:`contact_frame` of its normal.
    v, v_star : numpy.ndarray, shape (N,)
        The velocity at the start of the step and the free-flight velocity at its end.
    h, activation, impact_speed : float
        Step length; gap below which a contact is active; approach speed above
        which Newton restitution replaces the gap term (``u_n+ >= -e u_n-``).

    Returns
    -------
    ActiveContacts

    Examples
    --------
    A disc of radius 0.1 falling at 20 m/s from 0.15 above the floor is caught
    in the step that would take it through:

    >>> from mechmanip.lcp.contact_geometry import HalfSpace, contact_frame
    >>> floor = HalfSpace([0.0, 1.0], 0.0)
    >>> fall = np.array([0.0, -20.0, 0.0])
    >>> halfspace_contacts([np.zeros((1, 2))], np.full((1, 1, 1), 0.15), [0.1], [floor],
    ...                    [contact_frame(floor.normal, 2)], fall, fall, h=0.01,
    ...                    activation=1e-3, impact_speed=1e-3).count
    1
    """
    size = v.shape[0]
    dim = offsets[0].shape[1]
    dof = 3 if dim == 2 else 6
    parts: list[ActiveContacts] = []
    for i, (offset, radius) in enumerate(zip(offsets, radii, strict=True)):
        k = i * dof
        # no point moves faster than |v| (1 + max |r|) at the free-flight velocity
        reach = h * float(np.linalg.norm(v_star[k : k + dof]))
        reach *= 1.0 + float(np.max(np.linalg.norm(offset, axis=1), initial=0.0))
        for j, (plane, frame) in enumerate(zip(halfspaces, frames, strict=True)):
            n = plane.normal
            g = gaps[i, : offset.shape[0], j]
            idx = np.nonzero(g <= activation + reach)[0]
            if idx.size == 0:
                continue
            rows = jacobian_rows(size, i, offset[idx] - radius * n, frame.stacked)
            jn = rows[:, 0, :]
            # a point that would close its gap within this step (at the free-flight
            # velocity) is a contact now, so fast bodies are caught before they
            # penetrate (a later gap / h correction would throw them back out)
            near = g[idx] <= activation + h * np.maximum(0.0, -(jn @ v_star))
            if not np.all(near):
                idx, rows, jn = idx[near], rows[near], jn[near]
                if idx.size == 0:
                    continue
            nt = frame.basis.shape[0]
            target = gaps[i, idx, j] / h
            if plane.restitution > 0.0:
                un = jn @ v
                hit = un < -impact_speed
                target = np.where(hit, plane.restitution * un, target)  # u_n+ >= -e u_n-
            c = idx.size
            parts.append(
                ActiveContacts(
                    np.column_stack((np.full(c, i), idx, np.full(c, j))),
                    jn,
                    rows[:, 1 : 1 + nt, :],
                    np.broadcast_to(frame.basis, (c, *frame.basis.shape)),
                    rows[:, 1 + nt :, :],
                    np.broadcast_to(frame.pyramid, (c, *frame.pyramid.shape)),
                    np.full(c, plane.mu),
                    target,
                )
            )
    return ActiveContacts.concatenate(parts, dim, size)


def face_contacts(
    positions: FloatArray,
    rotations: Sequence[FloatArray],
    offsets: Sequence[FloatArray],
    faces: Sequence[Faces],
    radii: Sequence[float],
    mus: Sequence[float],
    *,
    edges: int,
    h: float,
    activation: float,
) -> ActiveContacts:
    """Contacts between one body's points and another body's faces.

    Each point takes the face of the other body with the largest gap among
    those whose extent it projects onto (the nearest face for a convex body);
    it is a contact when that gap is below ``activation``. The third key column
    is ``-1 - b`` for the body ``b`` whose face is touched; the contact's
    friction is the geometric mean ``sqrt(mu_a mu_b)``.

    Parameters
    ----------
    positions : numpy.ndarray, shape (bodies, d)
        Centres of mass (world frame).
    rotations : sequence of numpy.ndarray, shape (d, d)
        Body-to-world rotations.
    offsets : sequence of numpy.ndarray, shape (k_i, d)
        Candidate points' offsets from each centre of mass (world frame).
    faces : sequence of Faces
        Each body's faces relative to its centre of mass (body frame).
    radii, mus : sequence of float
    edges, h, activation
        Pyramid edges (spatial), step length, activation distance.

    Returns
    -------
    ActiveContacts

    Examples
    --------
    A disc resting on the top face of a box (both planar, no rotation):

    >>> from mechmanip import RigidBody
    >>> box, disc = RigidBody.planar_box(2.0, 1.0), RigidBody.disc(0.1)
    >>> found = face_contacts(np.array([[0.0, 0.0], [0.0, 0.6]]), [np.eye(2)] * 2,
    ...                       [box.points, disc.points], [box.faces(), disc.faces()],
    ...                       [0.0, 0.1], [0.5, 0.5], edges=8, h=0.01, activation=1e-3)
    >>> found.keys.tolist(), (found.jn.round(12) + 0.0).tolist()
    ([[1, 0, -1]], [[0.0, -1.0, 0.0, 0.0, 1.0, 0.0]])
    """
    d = positions.shape[1]
    dof = 3 if d == 2 else 6
    size = dof * positions.shape[0]
    parts: list[ActiveContacts] = []
    for b, (face_set, rot_b) in enumerate(zip(faces, rotations, strict=True)):
        if face_set.count == 0:
            continue
        normals = face_set.normal @ rot_b.T  # world normals
        if d == 2:
            axes = [np.column_stack((-normals[:, 1], normals[:, 0]))]
        else:
            t1 = face_set.tangent @ rot_b.T
            axes = [t1, cross3(normals, t1)]
        ranges = [
            np.column_stack((face_set.lower[:, k], face_set.upper[:, k])) for k in range(d - 1)
        ]
        for a, (offset, radius) in enumerate(zip(offsets, radii, strict=True)):
            if a == b:
                continue
            p = offset + positions[a]
            rel = p - positions[b]
            gap = rel @ normals.T - face_set.offset - radius  # (k, f)
            inside = np.ones(gap.shape, dtype=bool)
            for axis, limits in zip(axes, ranges, strict=True):
                along = rel @ axis.T
                inside &= (along >= limits[:, 0]) & (along <= limits[:, 1])
            gap = np.where(inside, gap, -np.inf)
            face = np.argmax(gap, axis=1)
            best = gap[np.arange(p.shape[0]), face]
            for k in np.nonzero(np.isfinite(best) & (best <= activation))[0]:
                frame = contact_frame(normals[face[k]], edges)
                n = frame.normal
                contact = p[k] - radius * n
                r_a = (contact - positions[a])[None, :]
                r_b = (contact - positions[b])[None, :]
                rows = jacobian_rows(size, a, r_a, frame.stacked) - jacobian_rows(
                    size, b, r_b, frame.stacked
                )
                nt = frame.basis.shape[0]
                parts.append(
                    ActiveContacts(
                        np.array([[a, k, -1 - b]]),
                        rows[:, 0, :],
                        rows[:, 1 : 1 + nt, :],
                        frame.basis[None, :, :],
                        rows[:, 1 + nt :, :],
                        frame.pyramid[None, :, :],
                        np.array([math.sqrt(mus[a] * mus[b])]),
                        np.array([best[k] / h]),
                    )
                )
    return ActiveContacts.concatenate(parts, d, size)
