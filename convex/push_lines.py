"""Lines of pushing, motion and force, and the voting theorem (Mason 2001, section 7.2).

At a pusher contact ``normal`` is the unit normal along which the pusher
pushes on the slider; the contact's tangent is the left direction
``t = (-ny, nx)``. The line of pushing runs along the pusher's velocity, the
line of motion along the slider point's velocity, the line of force along the
force on the slider, and the friction cone's edges ``l_L``, ``l_R`` are the
normal turned by ``+-atan(mu)`` (definition 7.5). Theorem 7.6 (the voting
theorem): the slider turns with the majority of the signs of the moments of
``l_P``, ``l_L`` and ``l_R`` about the centre of friction.

Examples
--------
>>> voting_theorem([0.5, -1.0], [0, 1], 0.3, [0, 1], [0, 0]).rotation
1
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.errors import ValidationError
from mechmanip.geometry import cross2, perp
from mechmanip.tolerances import GEOMETRY_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_friction, as_unit_vector, as_vector, frozen_copy

__all__ = [
    "DirectedLine",
    "Vote",
    "friction_cone_edges",
    "line_of_force",
    "line_of_motion",
    "line_of_pushing",
    "voting_theorem",
]


@dataclass(frozen=True, slots=True, eq=False)
class DirectedLine(ArrayValue):
    """A directed line through ``point`` along the unit ``direction`` (definition 7.5).

    Examples
    --------
    >>> line = DirectedLine([1.0, 0.0], [0.0, 1.0])
    >>> line.moment_about([0.0, 0.0])      # passes the origin counter-clockwise
    1.0
    """

    point: FloatArray
    direction: FloatArray

    def __post_init__(self) -> None:
        p = as_vector(self.point, 2, name="line point")
        d = as_vector(self.direction, 2, name="line direction")
        norm = float(np.linalg.norm(d))
        if norm <= GEOMETRY_ATOL:
            raise ValidationError("Expected a non-zero line direction, got (0, 0)")
        object.__setattr__(self, "point", frozen_copy(p))
        object.__setattr__(self, "direction", frozen_copy(d / norm))

    def moment_about(self, center: ArrayLike) -> float:
        """Moment of the unit line about ``center``: ``(p - c) x d`` (positive = CCW).

        Examples
        --------
        >>> DirectedLine([0, 1], [1, 0]).moment_about([0, 0])
        -1.0
        """
        c = as_vector(center, 2, name="center")
        return float(cross2(self.point - c, self.direction)) + 0.0


def line_of_pushing(contact_point: ArrayLike, pusher_velocity: ArrayLike) -> DirectedLine:
    """The line of pushing: through the contact, along the pusher's velocity (def. 7.5).

    Examples
    --------
    >>> line_of_pushing([0, 0], [0, 2]).direction
    array([0., 1.])
    """
    return DirectedLine(
        as_vector(contact_point, 2, name="contact point"),
        as_vector(pusher_velocity, 2, name="pusher velocity"),
    )


def line_of_motion(contact_point: ArrayLike, slider_twist: ArrayLike) -> DirectedLine:
    """The line of motion: through the contact, along the slider point's velocity.

    Examples
    --------
    >>> line_of_motion([1, 0], [0, 0, 1]).direction    # rotation about the origin
    array([0., 1.])
    """
    p = as_vector(contact_point, 2, name="contact point")
    q = as_vector(slider_twist, 3, name="slider twist")
    return DirectedLine(p, q[:2] + q[2] * perp(p))


def line_of_force(contact_point: ArrayLike, force: ArrayLike) -> DirectedLine:
    """The line of force: through the contact, along the force on the slider.

    Examples
    --------
    >>> line_of_force([0, 0], [3, 4]).direction
    array([0.6, 0.8])
    """
    return DirectedLine(
        as_vector(contact_point, 2, name="contact point"), as_vector(force, 2, name="force")
    )


def friction_cone_edges(
    contact_point: ArrayLike, normal: ArrayLike, mu: float
) -> tuple[DirectedLine, DirectedLine]:
    """The left and right edges ``(l_L, l_R)`` of the pusher's friction cone.

    The left edge is the normal turned counter-clockwise by ``atan(mu)``.

    Examples
    --------
    >>> import math
    >>> left, right = friction_cone_edges([0, 0], [0, 1], 1.0)
    >>> np.round(left.direction * math.sqrt(2), 12), np.round(right.direction * math.sqrt(2), 12)
    (array([-1.,  1.]), array([1., 1.]))
    """
    p = as_vector(contact_point, 2, name="contact point")
    n = as_unit_vector(normal, 2, name="normal")
    m = as_friction(mu)
    t = perp(n)
    return DirectedLine(p, n + m * t), DirectedLine(p, n - m * t)


@dataclass(frozen=True, slots=True, eq=False)
class Vote(ArrayValue):
    """The vote of theorem 7.6.

    Attributes
    ----------
    moments : numpy.ndarray, shape (3,)
        Moments about the centre of friction of ``l_P``, ``l_L``, ``l_R``.
    votes : tuple of int
        Their signs.
    rotation : int
        The majority: ``+1`` counter-clockwise, ``-1`` clockwise, ``0`` when
        the votes do not decide (a line through the centre of friction).

    Examples
    --------
    >>> voting_theorem([0, -1], [0, 1], 0.2, [0, 1], [0, 0]).votes   # through the centre
    (0, -1, 1)
    """

    moments: FloatArray
    votes: tuple[int, int, int]
    rotation: int


def voting_theorem(
    contact_point: ArrayLike,
    normal: ArrayLike,
    mu: float,
    pusher_velocity: ArrayLike,
    center_of_friction: ArrayLike,
    *,
    atol: float = GEOMETRY_ATOL,
) -> Vote:
    """The rotation sense of a pushed slider by the vote of three lines (theorem 7.6).

    ``l_P``, ``l_L`` and ``l_R`` vote with the sign of their moment about the
    centre of friction; the slider turns with the majority.

    Parameters
    ----------
    contact_point, normal : array_like, shape (2,)
        The contact and the normal along which the pusher pushes.
    mu : float
        Pusher-slider friction.
    pusher_velocity : array_like, shape (2,)
        Must push: ``pusher_velocity . normal > 0``.
    center_of_friction : array_like, shape (2,)

    Raises
    ------
    ValidationError
        If the pusher does not move into the slider.

    Examples
    --------
    >>> voting_theorem([1.0, -1.0], [0, 1], 0.2, [0, 1], [0, 0]).rotation
    1
    """
    p = as_vector(contact_point, 2, name="contact point")
    n = as_unit_vector(normal, 2, name="normal")
    v = as_vector(pusher_velocity, 2, name="pusher velocity")
    if float(v @ n) <= 0.0:
        raise ValidationError(
            f"Expected a pusher velocity into the slider (v . normal > 0), got {float(v @ n)!r}"
        )
    c = as_vector(center_of_friction, 2, name="center of friction")
    left, right = friction_cone_edges(p, n, mu)
    lines = (line_of_pushing(p, v), left, right)
    moments = np.array([ln.moment_about(c) for ln in lines])
    size = max(1.0, float(np.linalg.norm(p - c)))
    votes = tuple(0 if abs(m) <= atol * size else (1 if m > 0 else -1) for m in moments)
    total = sum(votes)
    return Vote(frozen_copy(moments), (votes[0], votes[1], votes[2]), int(np.sign(total)))
