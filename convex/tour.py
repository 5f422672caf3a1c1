"""Book examples of the convex engine for ``mechmanip tour``.

Examples
--------
>>> from mechmanip.convex.tour import square_and_pinwheel
>>> square_and_pinwheel().agrees
True
"""

from __future__ import annotations

from mechmanip.contact import Contact
from mechmanip.convex.closure import force_closure, form_closure
from mechmanip.tour import TourExample, TourResult

__all__ = ["EXAMPLES", "square_and_pinwheel", "two_finger_squeeze"]


def square_and_pinwheel() -> TourResult:
    """Figure 5.8: four frictionless fingers on the square close it; the pinwheel does not.

    Examples
    --------
    >>> square_and_pinwheel().computed
    'square: closure (margin 1); pinwheel: no closure'
    """
    square = [
        Contact.frictionless([-1, -1], [0, 1]),
        Contact.frictionless([-1, -1], [1, 0]),
        Contact.frictionless([1, 1], [0, -1]),
        Contact.frictionless([1, 1], [-1, 0]),
    ]
    pinwheel = [
        Contact.frictionless([1, -0.5], [-1, 0]),
        Contact.frictionless([-1, 0.5], [1, 0]),
        Contact.frictionless([0.5, 1], [0, -1]),
        Contact.frictionless([-0.5, -1], [0, 1]),
    ]
    a, b = form_closure(square), form_closure(pinwheel)
    computed = (
        f"square: {'closure' if a.holds else 'no closure'} (margin {a.margin:.3g}); "
        f"pinwheel: {'closure' if b.holds else 'no closure'}"
    )
    return TourResult(
        "square with four frictionless fingers, and the pinwheel",
        "section 5.3, figure 5.8",
        computed,
        "square: closure; pinwheel (all moments of one sign): no closure",
        a.holds and not b.holds,
    )


def two_finger_squeeze() -> TourResult:
    """Two opposed frictional fingers: force closure in the plane iff mu > 0.

    Examples
    --------
    >>> two_finger_squeeze().agrees
    True
    """
    results = []
    for mu in (0.0, 0.2):
        grasp = [Contact([1, 0], [-1, 0], mu=mu), Contact([-1, 0], [1, 0], mu=mu)]
        results.append(force_closure(grasp).holds)
    return TourResult(
        "two opposed fingers on a disc",
        "section 7.1 (planar frictional closure)",
        f"mu = 0: {'closure' if results[0] else 'no closure'}; "
        f"mu = 0.2: {'closure' if results[1] else 'no closure'}",
        "mu = 0: no closure; mu > 0: closure",
        results == [False, True],
    )


EXAMPLES: list[TourExample] = [square_and_pinwheel, two_finger_squeeze]
