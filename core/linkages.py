"""Planar mechanisms and their mobility: the four-bar, the elliptic trammel, Grübler's formula.

The four-bar linkage and the elliptic trammel (double slider) of Mason (2001)
figures 2.7-2.8, with their coupler poses and instantaneous centres (by
Kennedy's theorem), and the mobility of a linkage by Grübler's formula
(section 2.6).

Examples
--------
>>> from mechmanip.linkages import grubler
>>> grubler(4, [1, 1, 1, 1])  # the four-bar linkage
1
"""

from __future__ import annotations

import operator
from collections.abc import Iterable

import numpy as np

from mechmanip.errors import ValidationError
from mechmanip.geometry import perp
from mechmanip.oriented_plane import OrientedPoint
from mechmanip.tolerances import GEOMETRY_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_positive, as_real, as_vector

__all__ = [
    "elliptic_trammel_poses",
    "four_bar_instantaneous_center",
    "four_bar_joints",
    "four_bar_poses",
    "grubler",
    "grubler_loops",
]


# ---------------------------------------------------------------------------
# Mechanisms: the four-bar linkage and the elliptic trammel (figures 2.7-2.8)
# ---------------------------------------------------------------------------


def _check_branch(branch: int) -> float:
    if isinstance(branch, bool) or branch not in (1, -1):
        raise ValidationError(f"Expected branch to be +1 or -1, got {branch!r}")
    return float(branch)


def four_bar_joints(
    ground_a: ArrayLike,
    ground_b: ArrayLike,
    crank: float,
    coupler: float,
    rocker: float,
    crank_angles: ArrayLike,
    *,
    branch: int = 1,
    atol: float = GEOMETRY_ATOL,
) -> tuple[FloatArray, FloatArray]:
    """Return the moving joints ``A`` (crank-coupler) and ``B`` (coupler-rocker) of a four-bar.

    The crank ``O_a A`` turns about the ground pivot ``O_a`` at the absolute
    angle ``phi`` from the fixed x-axis, so ``A = O_a + crank (cos phi, sin phi)``;
    ``B`` is an intersection of the circle of radius ``coupler`` about ``A``
    with the circle of radius ``rocker`` about ``O_b``. The assembly branch
    chooses which: ``branch=+1`` puts ``B`` to the left of the directed line
    from ``A`` to ``O_b``, ``branch=-1`` to the right.

    Parameters
    ----------
    ground_a, ground_b : array_like of shape (2,)
        The ground pivots ``O_a`` (crank) and ``O_b`` (rocker).
    crank, coupler, rocker : float
        Link lengths ``|O_a A|``, ``|A B|``, ``|O_b B|``, positive.
    crank_angles : array_like of shape (N,)
        Crank angles ``phi`` (radians).
    branch : {1, -1}
        Assembly branch.
    atol : float
        Length tolerance of the closure test ``|coupler - rocker| <= |A O_b| <=
        coupler + rocker`` (default :data:`mechmanip.tolerances.GEOMETRY_ATOL`);
        within it the configuration is taken as the toggle position.

    Returns
    -------
    A, B : numpy.ndarray of shape (N, 2)

    Raises
    ------
    ShapeError, NonFiniteError
    ValidationError
        If a length is not positive, ``branch`` is not ``+1`` or ``-1``, or
        the linkage cannot be assembled at some crank angle (the message names
        the first such angle).

    References
    ----------
    Mason 2001, section 2.2, figure 2.7; section 2.6.

    Examples
    --------
    >>> import numpy as np
    >>> A, B = four_bar_joints([0, 0], [2, 0], 1.0, 2.0, 1.0, [np.pi / 2])
    >>> np.round(A, 12) + 0.0, np.round(B, 12) + 0.0
    (array([[0., 1.]]), array([[2., 1.]]))
    """
    oa = as_vector(ground_a, 2, name="ground_a")
    ob = as_vector(ground_b, 2, name="ground_b")
    r1 = as_positive(crank, name="crank")
    r2 = as_positive(coupler, name="coupler")
    r3 = as_positive(rocker, name="rocker")
    phi = as_finite_array(crank_angles, name="crank_angles", shape=(None,))
    sign = _check_branch(branch)
    a = oa + r1 * np.column_stack([np.cos(phi), np.sin(phi)])
    d = ob - a
    dist = np.linalg.norm(d, axis=1)
    slack = np.minimum(r2 + r3 - dist, dist - abs(r2 - r3))
    bad = np.flatnonzero((slack < -atol) | (dist <= atol))
    if bad.size:
        i = int(bad[0])
        raise ValidationError(
            f"Expected a four-bar linkage that closes at every crank angle, but at crank angle "
            f"{phi[i]:.6g} (index {i}) the distance from A to ground_b is {dist[i]:.6g}, "
            f"outside [|coupler - rocker|, coupler + rocker] = [{abs(r2 - r3):.6g}, "
            f"{r2 + r3:.6g}]: the linkage cannot be assembled there"
        )
    e = d / dist[:, None]
    along = (r2**2 - r3**2 + dist**2) / (2.0 * dist)
    height = np.sqrt(np.maximum(r2**2 - along**2, 0.0))
    b = a + along[:, None] * e + sign * height[:, None] * perp(e)
    return a, b


def four_bar_poses(
    ground_a: ArrayLike,
    ground_b: ArrayLike,
    crank: float,
    coupler: float,
    rocker: float,
    crank_angles: ArrayLike,
    *,
    branch: int = 1,
    atol: float = GEOMETRY_ATOL,
) -> FloatArray:
    """Return the poses of the coupler of a planar four-bar linkage.

    The coupler frame has its origin at the crank-coupler joint ``A`` and its
    x-axis toward the coupler-rocker joint ``B`` (see :func:`four_bar_joints`
    for the geometry, the assembly branch and the closure test). The angle
    column is unwrapped, so it is continuous along the samples.

    Parameters
    ----------
    ground_a, ground_b : array_like of shape (2,)
        Ground pivots of the crank and of the rocker.
    crank, coupler, rocker : float
        Link lengths, positive.
    crank_angles : array_like of shape (N,)
        Absolute crank angles (radians).
    branch : {1, -1}
        Assembly branch.
    atol : float
        Closure tolerance (default :data:`mechmanip.tolerances.GEOMETRY_ATOL`).

    Returns
    -------
    numpy.ndarray of shape (N, 3)
        Rows ``(x, y, theta)`` of the coupler frame.

    Raises
    ------
    ShapeError, NonFiniteError
    ValidationError
        If the linkage cannot be assembled at some crank angle.

    References
    ----------
    Mason 2001, section 2.2, figures 2.7-2.8.

    Examples
    --------
    >>> import numpy as np
    >>> poses = four_bar_poses([0, 0], [2, 0], 1.0, 2.0, 1.0, [np.pi / 2])
    >>> np.round(poses, 12) + 0.0
    array([[0., 1., 0.]])
    >>> four_bar_poses([0, 0], [5, 0], 1.0, 1.0, 1.0, [0.0])  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    mechmanip.errors.ValidationError: Expected a four-bar linkage ... at crank angle 0 (index 0) ...
    """
    a, b = four_bar_joints(
        ground_a, ground_b, crank, coupler, rocker, crank_angles, branch=branch, atol=atol
    )
    theta = np.unwrap(np.arctan2(b[:, 1] - a[:, 1], b[:, 0] - a[:, 0]))
    return np.column_stack([a, theta])


def four_bar_instantaneous_center(
    ground_a: ArrayLike,
    ground_b: ArrayLike,
    crank: float,
    coupler: float,
    rocker: float,
    crank_angle: float,
    *,
    branch: int = 1,
    atol: float = GEOMETRY_ATOL,
) -> OrientedPoint:
    """Return the instantaneous centre of a four-bar's coupler by Kennedy's theorem.

    The velocity of ``A`` is perpendicular to the crank and that of ``B`` to
    the rocker, so the coupler's centre lies on both the crank line
    ``O_a A`` and the rocker line ``O_b B`` (the theorem of three centres;
    Mason's construction of figure 2.7). The lines are intersected in
    homogeneous coordinates, so parallel lines give the ideal point along
    them (the coupler translates). The label is the sense of the coupler's
    rotation when the crank turns counter-clockwise (``phi`` increasing): the
    representative is chosen so that the twist about it moves ``A`` the way
    the crank does.

    Parameters
    ----------
    ground_a, ground_b : array_like of shape (2,)
        Ground pivots of the crank and of the rocker.
    crank, coupler, rocker : float
        Link lengths, positive.
    crank_angle : float
        The crank angle ``phi`` (radians).
    branch : {1, -1}
        Assembly branch (see :func:`four_bar_joints`).
    atol : float
        Length tolerance for closure and for the dead-point test: the centre
        is undefined when ``A`` lies within ``atol`` of the rocker line
        (coupler and rocker aligned, where the crank cannot drive the
        linkage). Default :data:`mechmanip.tolerances.GEOMETRY_ATOL`.

    Returns
    -------
    OrientedPoint

    Raises
    ------
    ValidationError
        If the linkage cannot be assembled, or the crank is at a dead point.

    References
    ----------
    Mason 2001, section 2.2, figure 2.7.

    Examples
    --------
    A parallelogram linkage translates, so its centre is at infinity:

    >>> import numpy as np
    >>> four_bar_instantaneous_center([0, 0], [2, 0], 1.0, 2.0, 1.0, np.pi / 2).is_at_infinity()
    True
    >>> c = four_bar_instantaneous_center([0, 0], [3, 0], 1.0, 2.0, 2.0, np.pi / 2)
    >>> c.sign, np.round(c.euclidean, 6)
    (-1, array([0.      , 4.480702]))
    """
    phi = as_real(crank_angle, name="crank_angle")
    a_all, b_all = four_bar_joints(
        ground_a, ground_b, crank, coupler, rocker, [phi], branch=branch, atol=atol
    )
    oa = as_vector(ground_a, 2, name="ground_a")
    ob = as_vector(ground_b, 2, name="ground_b")
    a, b = a_all[0], b_all[0]
    crank_line = np.cross(np.append(oa, 1.0), np.append(a, 1.0))
    rocker_line = np.cross(np.append(ob, 1.0), np.append(b, 1.0))
    rocker_line = rocker_line / np.linalg.norm(rocker_line[:2])
    if abs(float(rocker_line @ np.append(a, 1.0))) <= atol:
        raise ValidationError(
            f"Expected a configuration the crank can drive, got a dead point at crank angle "
            f"{phi:.6g}: coupler and rocker are aligned, so the coupler's instantaneous "
            "centre is A itself and the crank cannot move"
        )
    crank_line = crank_line / np.linalg.norm(crank_line[:2])
    h = np.cross(crank_line, rocker_line)
    # Orient the ray: the twist (h1, -h0, h2) about h must move A like the crank does.
    v_a = np.array([h[1] - h[2] * a[1], -h[0] + h[2] * a[0]])
    if float(v_a @ perp(a - oa)) < 0.0:
        h = -h
    return OrientedPoint(h)


def elliptic_trammel_poses(length: float, angles: ArrayLike) -> FloatArray:
    """Return the coupler poses of the elliptic trammel (double slider) of figure 2.8.

    A coupler of length ``L`` has end ``A`` sliding on the fixed x-axis and
    end ``B`` on the fixed y-axis. With the coupler angle ``theta`` from the
    x-axis, ``B - A = L (cos theta, sin theta)``, so ``A = (-L cos theta, 0)``
    and ``B = (0, L sin theta)``. The coupler frame has its origin at ``A``
    and its x-axis toward ``B``. The book notes this mechanism's centrodes
    are circles (the fixed one of radius ``L`` about the origin, the moving one
    of radius ``L/2`` about the coupler's midpoint), points of the coupler
    sweep ellipses and the coupler envelopes an astroid.

    Parameters
    ----------
    length : float
        Coupler length ``L > 0``.
    angles : array_like of shape (N,)
        Coupler angles ``theta`` (radians).

    Returns
    -------
    numpy.ndarray of shape (N, 3)
        Rows ``(-L cos theta, 0, theta)``.

    Raises
    ------
    ShapeError, NonFiniteError
        If ``length`` is not positive or the angles are not a finite 1-D array.

    References
    ----------
    Mason 2001, section 2.2, figures 2.7-2.8.

    Examples
    --------
    >>> import numpy as np
    >>> elliptic_trammel_poses(2.0, [0.0, np.pi / 2]).round(12) + 0.0
    array([[-2.        ,  0.        ,  0.        ],
           [ 0.        ,  0.        ,  1.57079633]])
    """
    ell = as_positive(length, name="length")
    theta = as_finite_array(angles, name="angles", shape=(None,))
    return np.column_stack([-ell * np.cos(theta), np.zeros_like(theta), theta])


# ---------------------------------------------------------------------------
# Mobility: Grübler's formula (section 2.6)
# ---------------------------------------------------------------------------


def _as_count(value: int, name: str, minimum: int) -> int:
    if isinstance(value, bool):
        raise ValidationError(f"Expected {name} to be an integer, got {value!r}")
    try:
        n = operator.index(value)
    except TypeError:
        raise ValidationError(f"Expected {name} to be an integer, got {value!r}") from None
    if n < minimum:
        raise ValidationError(f"Expected {name} >= {minimum}, got {n}")
    return int(n)


def _joint_freedoms(joint_freedoms: Iterable[int], m: int) -> list[int]:
    if isinstance(joint_freedoms, (str, bytes)):
        raise ValidationError(
            f"Expected joint_freedoms as a sequence of integers, got {joint_freedoms!r}"
        )
    try:
        values = list(joint_freedoms)
    except TypeError:
        raise ValidationError(
            f"Expected joint_freedoms as a sequence of integers, got {joint_freedoms!r}"
        ) from None
    out = []
    for i, f in enumerate(values):
        k = _as_count(f, f"joint_freedoms[{i}]", 0)
        if k > m:
            raise ValidationError(
                f"Expected joint_freedoms[{i}] between 0 and {m} (the freedoms of a free "
                f"body), got {k}"
            )
        out.append(k)
    return out


def grubler(n_links: int, joint_freedoms: Iterable[int], *, spatial: bool = False) -> int:
    """Return the mobility of a linkage by Grübler's formula.

    ``M = m (N - g - 1) + sum_i f_i`` where ``N`` counts the links including
    the fixed (ground) link, ``g`` is the number of joints, ``f_i`` the
    freedoms of joint ``i``, and ``m = 3`` for planar, ``6`` for spatial
    linkages (eq. 2.21-2.25). The formula assumes independent joint
    constraints; it can undercount (e.g. the spatial formula applied to a
    planar mechanism) and a negative value means an overconstrained
    structure.

    Parameters
    ----------
    n_links : int
        Number of links ``N >= 1``, counting the ground.
    joint_freedoms : iterable of int
        Freedoms of each joint (revolute and prismatic 1, cylindrical 2,
        spherical 3, ...), each between 0 and ``m``.
    spatial : bool
        Use the spatial formula (``m = 6``) instead of the planar (``m = 3``).

    Returns
    -------
    int

    Raises
    ------
    ValidationError
        If a count is not an integer or out of range.

    References
    ----------
    Mason 2001, section 2.6, eq. 2.21-2.25; section 4.3 (figure 4.7).

    Examples
    --------
    >>> grubler(4, [1, 1, 1, 1])  # four-bar
    1
    >>> grubler(5, [1] * 5)  # five-bar
    2
    >>> grubler(3, [1, 1, 1])  # triangle: a structure
    0
    >>> grubler(11, [1] * 9 + [3] * 3, spatial=True)  # three-finger hand, figure 4.7
    6
    """
    m = 6 if spatial else 3
    n = _as_count(n_links, "n_links", 1)
    freedoms = _joint_freedoms(joint_freedoms, m)
    return m * (n - len(freedoms) - 1) + sum(freedoms)


def grubler_loops(joint_freedoms: Iterable[int], n_loops: int, *, spatial: bool = False) -> int:
    """Return the mobility of a linkage with ``l`` independent loops: ``M = sum f_i - m l``.

    The loop form of Grübler's formula (section 2.6): each independent loop
    adds ``m`` constraints (``m = 3`` planar, ``6`` spatial); it equals
    :func:`grubler` when ``l = g - N + 1``.

    Parameters
    ----------
    joint_freedoms : iterable of int
        Freedoms of each joint, each between 0 and ``m``.
    n_loops : int
        Number of independent loops ``l >= 0``.
    spatial : bool
        Use ``m = 6`` instead of ``m = 3``.

    Returns
    -------
    int

    Raises
    ------
    ValidationError
        If a count is not an integer or out of range.

    References
    ----------
    Mason 2001, section 2.6; section 4.3.

    Examples
    --------
    >>> grubler_loops([1, 1, 1, 1], 1)  # four-bar
    1
    >>> grubler_loops([1] * 9 + [3] * 3, 2, spatial=True)  # figure 4.7
    6
    """
    m = 6 if spatial else 3
    freedoms = _joint_freedoms(joint_freedoms, m)
    loops = _as_count(n_loops, "n_loops", 0)
    return sum(freedoms) - m * loops
