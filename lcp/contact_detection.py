"""Which contacts enter a time step, and their Jacobian rows (Stewart and Trinkle 1996).

A step of length ``h`` is posed on the contacts whose gap is below
``activation`` plus the distance the point would travel toward the surface
in the step at its free-flight velocity ``v*`` (so a fast body is caught
before it penetrates). Two kinds of contact are found:

* :func:`halfspace_contacts`: a body's candidate points against the fixed
  half-spaces (the gap of a point ``p`` with surface offset ``r`` is
  ``n . p - c - r``);
* :func:`face_contacts`: contacts between bodies. Two bodies with faces
  (:meth:`mechmanip.RigidBody.faces`) touch along the face of least
  penetration (the separating-axis choice; ties keep the previous step's
  face, never rounding), at the corners of its overlap with the other body's
  opposed face (clipping); a body without faces (disc, sphere) touches with
  each point the face of least penetration among those it projects onto.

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
from mechmanip.tolerances import STEP_FACE_TIE_RTOL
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


def _contact_part(
    size: int, incident: int, reference: int, keys: np.ndarray, points: FloatArray,
    normal: FloatArray, gaps: FloatArray, positions: FloatArray, mu: float, edges: int,
    h: float,
) -> ActiveContacts:  # fmt: skip
    """Contacts at world ``points`` (one normal) pushing body ``incident`` along ``normal``
    (away from body ``reference``, which takes the reaction)."""
    frame = contact_frame(normal, edges)
    rows = jacobian_rows(size, incident, points - positions[incident], frame.stacked)
    rows -= jacobian_rows(size, reference, points - positions[reference], frame.stacked)
    nt, c = frame.basis.shape[0], points.shape[0]
    return ActiveContacts(
        np.column_stack((np.full(c, incident), keys, np.full(c, -1 - reference))),
        rows[:, 0, :], rows[:, 1 : 1 + nt, :],
        np.broadcast_to(frame.basis, (c, *frame.basis.shape)), rows[:, 1 + nt :, :],
        np.broadcast_to(frame.pyramid, (c, *frame.pyramid.shape)), np.full(c, mu), gaps / h,
    )  # fmt: skip


class _WorldFaces:
    """One body's faces in the world frame: normals, plane offsets ``n . x = c``, tangent
    axes (origin at the centre of mass) with their ranges, and extents."""

    __slots__ = ("axes", "count", "extent", "lower", "normal", "offset", "upper")

    def __init__(self, faces: Faces, position: FloatArray, rotation: FloatArray) -> None:
        d = position.shape[0]
        self.count = faces.count
        self.normal = faces.normal @ rotation.T
        self.offset = faces.offset + self.normal @ position  # world planes
        t1 = faces.tangent @ rotation.T
        self.axes = [t1] if d == 2 else [t1, cross3(self.normal, t1)]
        self.lower, self.upper = faces.lower, faces.upper
        self.extent = np.prod(faces.upper - faces.lower, axis=1)

    def corners(self, f: int, position: FloatArray) -> FloatArray:
        """The corners of face ``f`` in the world frame, in order around the face."""
        centre = position + self.normal[f] * (self.offset[f] - self.normal[f] @ position)
        lo, hi = self.lower[f], self.upper[f]
        if len(self.axes) == 1:
            t = self.axes[0][f]
            return np.array([centre + lo[0] * t, centre + hi[0] * t])
        t1, t2 = self.axes[0][f], self.axes[1][f]
        ab = [(lo[0], lo[1]), (hi[0], lo[1]), (hi[0], hi[1]), (lo[0], hi[1])]
        return np.array([centre + u * t1 + v * t2 for u, v in ab])


def _clip(polygon: FloatArray, axis: FloatArray, origin: float, lo: float, hi: float) -> FloatArray:
    """Sutherland-Hodgman: the part of a polygon (a segment in 2-D: two points, not closed)
    with ``lo <= axis . p - origin <= hi``."""
    closed = polygon.shape[0] > 2
    for bound, sign in ((lo, 1.0), (hi, -1.0)):
        if polygon.shape[0] == 0:
            return polygon
        s = sign * (polygon @ axis - origin - bound)  # >= 0 inside
        out: list[FloatArray] = []
        count = polygon.shape[0]
        for i in range(count if closed else count - 1):
            j = (i + 1) % count
            p, q, sp, sq = polygon[i], polygon[j], s[i], s[j]
            if sp >= 0.0:
                out.append(p)
            if (sp >= 0.0) != (sq >= 0.0):
                out.append(p + (q - p) * (sp / (sp - sq)))
        if not closed and s[-1] >= 0.0:
            out.append(polygon[-1])
        polygon = np.array(out).reshape(-1, polygon.shape[1])
    return polygon


def _manifold(
    a: int, b: int, world: Sequence[_WorldFaces], points: Sequence[FloatArray],
    positions: FloatArray, tie: float, choices: dict[tuple[int, ...], int] | None,
) -> tuple[int, int, int, FloatArray, FloatArray] | None:  # fmt: skip
    """The reference face of a pair of polytopes by least penetration, and the clipped
    incident face: ``(reference, incident, face, points, gaps)``."""
    sep_b = (points[a] @ world[b].normal.T - world[b].offset).min(axis=0)  # faces of b
    sep_a = (points[b] @ world[a].normal.T - world[a].offset).min(axis=0)
    seps = np.concatenate((sep_b, sep_a))
    best = float(seps.max())
    previous = None if choices is None else choices.get((a, b))
    if previous is not None and seps[previous] >= best - tie:
        pick = previous  # a tie (or near one) keeps the previous step's face
    else:
        extent = np.concatenate((world[b].extent, world[a].extent))
        near = np.nonzero(seps >= best - tie)[0]
        pick = int(near[np.argmax(extent[near])])  # among ties, the larger face
    if choices is not None:
        choices[(a, b)] = pick
    fb = world[b].count
    ref, inc, face = (b, a, pick) if pick < fb else (a, b, pick - fb)
    rw, iw = world[ref], world[inc]
    n = rw.normal[face]
    g = int(np.argmin(iw.normal @ n))  # the incident face: the most anti-parallel
    poly = iw.corners(g, positions[inc])
    for axis, lo, hi in zip(
        (x[face] for x in rw.axes), rw.lower[face], rw.upper[face], strict=True
    ):
        margin = STEP_FACE_TIE_RTOL * (hi - lo)
        poly = _clip(poly, axis, float(axis @ positions[ref]), lo - margin, hi + margin)
    if poly.shape[0] > 1:  # drop repeated vertices (a corner on a clip line)
        keep = np.ones(poly.shape[0], dtype=bool)
        for i in range(1, poly.shape[0]):
            keep[i] = bool(np.min(np.abs(poly[:i][keep[:i]] - poly[i]).max(axis=1)) > tie)
        poly = poly[keep]
    gaps = poly @ n - rw.offset[face]
    return ref, inc, face, poly, gaps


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
    choices: dict[tuple[int, ...], int] | None = None,
) -> ActiveContacts:
    """Contacts between bodies: polytope against polytope, and points against faces.

    * Two bodies with faces (boxes, polygons): the contact normal is the normal
      of the *reference face*, the face of either body of least penetration
      (largest separation of the other body's points, as in the separating-axis
      test); separations within ``STEP_FACE_TIE_RTOL`` of the pair's size are
      ties, decided for the face chosen at the previous step (``choices``),
      else for the larger face. The other body's face most opposed to it (the
      incident face) is clipped to the reference face's extent; the clipped
      corners within ``activation`` are the contacts (so a box on a box
      with aligned or offset corners has its whole overlap as support: the
      corners of both boxes and, in 3-D, the crossings of their edges).
    * A body without faces (a disc, a sphere, points with a radius) against a
      body with faces: each point takes the face of least penetration among
      those whose extent it projects onto (ties as above, per point).

    The key of a contact is ``(incident body, point, -1 - reference body)``;
    ``point`` is the index of the incident body's point at the contact, or
    ``-1`` for a clipped point that is not one of them. The contact's friction
    is the geometric mean ``sqrt(mu_a mu_b)``.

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
    choices : dict, optional
        The faces chosen at the previous step, updated in place (pass the same
        dict every step to keep choices on ties).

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

    Two equal boxes stacked with aligned corners: the normal is vertical (the
    side faces touch only at the corners, with the whole width penetrating):

    >>> a = RigidBody.planar_box(1.0, 1.0)
    >>> found = face_contacts(np.array([[0.0, 0.5], [0.0, 1.5]]), [np.eye(2)] * 2,
    ...                       [a.points, a.points], [a.faces(), a.faces()],
    ...                       [0.0, 0.0], [0.5, 0.5], edges=8, h=0.01, activation=1e-3)
    >>> found.count, (found.jn[:, :2].round(12) + 0.0).tolist()
    (2, [[0.0, -1.0], [0.0, -1.0]])
    """
    nbodies, d = positions.shape
    dof = 3 if d == 2 else 6
    size = dof * nbodies
    world = [_WorldFaces(f, positions[i], rotations[i]) for i, f in enumerate(faces)]
    points = [offsets[i] + positions[i] for i in range(nbodies)]
    reach = [
        float(np.max(np.linalg.norm(offsets[i], axis=1), initial=0.0)) + radii[i]
        for i in range(nbodies)
    ]
    if any(f.count for f in faces):  # faces reach past the points only for odd shapes
        for i, f in enumerate(faces):
            if f.count:
                reach[i] = max(reach[i], float(np.abs(f.offset).max()))
    parts: list[ActiveContacts] = []
    for a in range(nbodies):
        for b in range(a + 1, nbodies):
            gap_centres = float(np.linalg.norm(positions[a] - positions[b]))
            if gap_centres > reach[a] + reach[b] + activation:
                continue  # bounding spheres apart
            mu = math.sqrt(mus[a] * mus[b])
            scale = max(reach[a], reach[b])
            tie = STEP_FACE_TIE_RTOL * scale
            if world[a].count and world[b].count:
                found = _manifold(a, b, world, points, positions, tie, choices)
                if found is None:
                    continue
                ref, inc, face, poly, gaps = found
                n = world[ref].normal[face]
                radius = radii[a] + radii[b]
                gaps = gaps - radius
                near = gaps <= activation
                if not near.any():
                    continue
                poly, gaps = poly[near], gaps[near]
                # the incident body's point at each contact, or -1 for a clipped point
                dist = np.abs(points[inc][None, :, :] - poly[:, None, :]).max(axis=2)
                k = np.argmin(dist, axis=1)
                keys = np.where(dist[np.arange(k.shape[0]), k] <= tie, k, -1)
                parts.append(
                    _contact_part(size, inc, ref, keys, poly, n, gaps, positions, mu, edges, h)
                )
                continue
            for inc, ref in ((a, b), (b, a)):
                if world[ref].count == 0 or world[inc].count:
                    continue
                parts.extend(
                    _point_contacts(inc, ref, world, points, positions, radii[inc], tie,
                                    choices, size, mu, edges, h, activation)
                )  # fmt: skip
    return ActiveContacts.concatenate(parts, d, size)


def _point_contacts(
    inc: int, ref: int, world: Sequence[_WorldFaces], points: Sequence[FloatArray],
    positions: FloatArray, radius: float, tie: float,
    choices: dict[tuple[int, ...], int] | None, size: int, mu: float, edges: int, h: float,
    activation: float,
) -> list[ActiveContacts]:  # fmt: skip
    """Points of a body without faces (discs, spheres) against another body's faces."""
    rw = world[ref]
    p = points[inc]
    rel = p - positions[ref]
    gap = p @ rw.normal.T - rw.offset - radius  # (k, f)
    inside = np.ones(gap.shape, dtype=bool)
    for k, axis in enumerate(rw.axes):
        along = rel @ axis.T
        margin = STEP_FACE_TIE_RTOL * (rw.upper[:, k] - rw.lower[:, k])
        inside &= (along >= rw.lower[:, k] - margin) & (along <= rw.upper[:, k] + margin)
    gap = np.where(inside, gap, -np.inf)
    out: list[ActiveContacts] = []
    for k in range(p.shape[0]):
        best = float(gap[k].max())
        if not math.isfinite(best) or best > activation:
            continue
        previous = None if choices is None else choices.get((inc, ref, k))
        if previous is not None and gap[k, previous] >= best - tie:
            face = previous
        else:
            near = np.nonzero(gap[k] >= best - tie)[0]
            face = int(near[np.argmax(rw.extent[near])])
        if choices is not None:
            choices[(inc, ref, k)] = face
        n = rw.normal[face]
        g = float(gap[k, face])
        out.append(
            _contact_part(size, inc, ref, np.array([k]), (p[k] - radius * n)[None, :], n,
                          np.array([g]), positions, mu, edges, h)
        )  # fmt: skip
    return out
