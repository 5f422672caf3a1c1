"""The book's statics scenes as functions, shared by the tour, the tests and the notebooks.

Each returns contacts (and a load where the example has one) in the book's
geometry, with the signs the PDF text lost restored and checked.

Examples
--------
>>> from mechmanip.convex.examples import pipe_clamp
>>> contacts, load = pipe_clamp(5.0)
>>> len(contacts), load.tolist()
(2, [-1.0, 0.0, 5.0])
"""

from __future__ import annotations

import math

import numpy as np

from mechmanip.contact import Contact
from mechmanip.typing import FloatArray
from mechmanip.validation import as_friction, as_positive, as_real

__all__ = [
    "beam_in_chasm",
    "block_on_incline",
    "pinwheel_fingers",
    "pipe_clamp",
    "square_fingers",
    "triangle_grasp",
]


def square_fingers() -> list[Contact]:
    """Figure 5.8: the square ``[-1, 1]^2`` with frictionless fingers at ``(-1, -1)``
    pushing ``+y`` and ``+x`` and at ``(1, 1)`` pushing ``-y`` and ``-x``; their
    wrenches are ``(0, 1, -1)``, ``(1, 0, 1)``, ``(0, -1, -1)``, ``(-1, 0, 1)``.

    Examples
    --------
    >>> [c.normal_wrench().tolist() for c in square_fingers()][:2]
    [[0.0, 1.0, -1.0], [1.0, 0.0, 1.0]]
    """
    return [
        Contact.frictionless([-1.0, -1.0], [0.0, 1.0]),
        Contact.frictionless([-1.0, -1.0], [1.0, 0.0]),
        Contact.frictionless([1.0, 1.0], [0.0, -1.0]),
        Contact.frictionless([1.0, 1.0], [-1.0, 0.0]),
    ]


def pinwheel_fingers() -> list[Contact]:
    """The square's fingers moved to a pinwheel: one per side, every moment negative.

    Examples
    --------
    >>> [float(c.normal_wrench()[2]) for c in pinwheel_fingers()]
    [-0.5, -0.5, -0.5, -0.5]
    """
    return [
        Contact.frictionless([1.0, -0.5], [-1.0, 0.0]),
        Contact.frictionless([-1.0, 0.5], [1.0, 0.0]),
        Contact.frictionless([0.5, 1.0], [0.0, -1.0]),
        Contact.frictionless([-0.5, -1.0], [0.0, 1.0]),
    ]


def pipe_clamp(distance: float, mu: float = 0.25) -> tuple[list[Contact], FloatArray]:
    """Figure 6.5: the pipe clamp, with the force applied at ``distance`` from the pipe centre.

    The pipe (diameter 2) lies along ``x``; the sliding element (length 2)
    touches the pipe's top at ``x = 0`` and its bottom at ``x = 2``. The applied
    force ``(-1, 0)`` acts on the face along the line ``y = distance``. The
    clamp jams (equilibrium exists) iff ``distance >= 4`` for ``mu = 0.25``;
    for ``mu <= 1`` iff ``distance >= 1 / mu``: with both contact forces on the
    edges of their friction cones the moment balance ``d F = 2 n + t1 - t2``
    and ``F = t1 + t2 <= 2 mu n`` give ``d >= 2 n / F = 1 / mu``. For
    ``mu > 1`` it jams at every ``distance``: the line between the contacts
    (at 45 degrees to the normals) is then inside both friction cones, so the
    two contacts are in force closure and balance any load.

    Examples
    --------
    >>> pipe_clamp(4.0)[0][0].point.tolist()
    [0.0, 1.0]
    """
    d = as_real(distance, name="distance")
    m = as_friction(mu)
    contacts = [Contact([0.0, 1.0], [0.0, 1.0], mu=m), Contact([2.0, -1.0], [0.0, -1.0], mu=m)]
    return contacts, np.array([-1.0, 0.0, d])


def block_on_incline(
    alpha: float, mu: float, *, half_width: float = 1.0, height: float = 0.1
) -> tuple[list[Contact], FloatArray]:
    """Figure 6.3: a block on a plane inclined by ``alpha``, in the incline's frame.

    Two supports at ``(-half_width, 0)`` and ``(half_width, 0)`` push along
    ``+y``; unit weight acts at ``(0, height)`` along ``(-sin alpha, -cos alpha)``.
    With a low block (``height * tan(alpha) < half_width``) it stays iff
    ``tan(alpha) <= mu`` (eq. 6.9).

    Examples
    --------
    >>> contacts, load = block_on_incline(0.0, 0.5)
    >>> load.tolist()
    [-0.0, -1.0, 0.0]
    """
    a = as_real(alpha, name="alpha")
    m = as_friction(mu)
    w = as_positive(half_width, name="half_width")
    h = as_positive(height, name="height", allow_zero=True)
    feet = [Contact([-w, 0.0], [0.0, 1.0], mu=m), Contact([w, 0.0], [0.0, 1.0], mu=m)]
    force = np.array([-math.sin(a), -math.cos(a)])
    return feet, np.array([force[0], force[1], -h * force[0]])


def beam_in_chasm(mu: float, *, tilt: float = 0.2) -> list[Contact]:
    """Figure 6.9: a beam wedged between the walls of a chasm, tilted by ``tilt``.

    The beam of half-length 1 touches the left wall at its lower end and the
    right wall at its upper end; each wall pushes horizontally inward. The two
    contacts close the beam iff the line between them lies inside both friction
    cones, i.e. ``tan(tilt) < mu``.

    Examples
    --------
    >>> [c.normal.tolist() for c in beam_in_chasm(0.3)]
    [[1.0, 0.0], [-1.0, 0.0]]
    """
    m = as_friction(mu)
    t = as_real(tilt, name="tilt")
    end = np.array([math.cos(t), math.sin(t)])
    return [Contact(-end, [1.0, 0.0], mu=m), Contact(end, [-1.0, 0.0], mu=m)]


def triangle_grasp(mu: float) -> list[Contact]:
    """Figure 6.10: one finger on each edge of the triangle ``(0,0), (4,0), (1,3)``.

    The fingers sit at fractions 0.3, 0.55 and 0.6 along the edges and push
    along the inward normals. Frictionless, three fingers never close
    (theorem 5.6); with enough friction they do.

    Examples
    --------
    >>> [round(float(x), 6) for x in triangle_grasp(0.5)[0].point]
    [1.2, 0.0]
    """
    m = as_friction(mu)
    vertices = np.array([[0.0, 0.0], [4.0, 0.0], [1.0, 3.0]])
    contacts = []
    for i, s in enumerate((0.3, 0.55, 0.6)):
        a, b = vertices[i], vertices[(i + 1) % 3]
        edge = b - a
        inward = np.array([-edge[1], edge[0]]) / float(np.linalg.norm(edge))
        contacts.append(Contact(a + s * edge, inward, mu=m))
    return contacts
