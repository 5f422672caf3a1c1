"""Kinematic models of contact and number synthesis of grasp (Mason 2001, section 4.3).

A contact between a finger and an object is modelled as a joint; Salisbury's
taxonomy (figure 4.8) gives its freedoms. A hand is a palm (the fixed link),
fingers that are serial chains of joints, and one grasped object; each finger
touches the object through one contact. Grübler's formula
(:func:`mechmanip.planar.grubler`) then gives Salisbury's four measures:

``M``
    mobility of the whole system with the finger joints free;
``M'``
    mobility with the finger joints locked;
``C``
    connectivity of the object relative to the fixed palm, joints free;
``C'``
    connectivity of the object relative to the palm, joints locked.

The connectivity counts the freedoms of the object alone: each finger is a
chain between palm and object whose freedoms ``f_i`` (joints plus contact)
allow at most ``c_i = min(m, f_i)`` relative freedoms, and the chains act in
parallel, so Grübler's formula on the two-link system palm-object with one
"joint" of ``c_i`` freedoms per finger gives ``m - sum_i (m - c_i)``, clipped
to ``[0, m]`` (``m = 6`` spatial, ``3`` planar). Equivalently
``C = max(0, M) - max(0, M_idle)``, the mobility minus the finger motions
that leave the object still. A design is accepted when ``C = 6`` and
``C' <= 0`` (in fact ``C' = 0``): free joints let the object move
arbitrarily, locked joints immobilise it. Like Grübler's formula these are
counts assuming independent constraints.

Examples
--------
>>> from mechmanip.planning.mobility import figure_4_7_hand, grasp_mobility
>>> grasp_mobility(figure_4_7_hand())
GraspMobility(mobility=6, mobility_locked=-3, connectivity=6, connectivity_locked=0)
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from mechmanip.errors import ValidationError
from mechmanip.planar import grubler

__all__ = [
    "LINE_WITHOUT_FRICTION",
    "LINE_WITH_FRICTION",
    "NO_CONTACT",
    "PLANAR_WITHOUT_FRICTION",
    "PLANAR_WITH_FRICTION",
    "POINT_WITHOUT_FRICTION",
    "POINT_WITH_FRICTION",
    "SALISBURY_CONTACTS",
    "SOFT_FINGER",
    "ContactType",
    "Finger",
    "GraspMobility",
    "figure_4_7_hand",
    "grasp_mobility",
    "salisbury_satisfied",
]


@dataclass(frozen=True, slots=True)
class ContactType:
    """A kind of finger-object contact modelled as a joint with ``freedoms`` freedoms.

    Attributes
    ----------
    name : str
    freedoms : int
        Relative freedoms the contact leaves between finger and object
        (0 to 6 in space); the contact imposes ``6 - freedoms`` constraints.

    Examples
    --------
    >>> POINT_WITH_FRICTION
    ContactType(name='point contact with friction', freedoms=3)
    >>> POINT_WITH_FRICTION.constraints
    3
    """

    name: str
    freedoms: int

    def __post_init__(self) -> None:
        f = self.freedoms
        if isinstance(f, bool) or not isinstance(f, int) or not 0 <= f <= 6:
            raise ValidationError(f"Expected contact freedoms as an integer 0..6, got {f!r}")

    @property
    def constraints(self) -> int:
        """Spatial constraints imposed, ``6 - freedoms``.

        Examples
        --------
        >>> SOFT_FINGER.constraints
        4
        """
        return 6 - self.freedoms


NO_CONTACT = ContactType("no contact", 6)
POINT_WITHOUT_FRICTION = ContactType("point contact without friction", 5)
LINE_WITHOUT_FRICTION = ContactType("line contact without friction", 4)
POINT_WITH_FRICTION = ContactType("point contact with friction", 3)
PLANAR_WITHOUT_FRICTION = ContactType("planar contact without friction", 3)
SOFT_FINGER = ContactType("soft finger", 2)
LINE_WITH_FRICTION = ContactType("line contact with friction", 1)
PLANAR_WITH_FRICTION = ContactType("planar contact with friction", 0)

#: Salisbury's table of contact types, in the order of figure 4.8.
SALISBURY_CONTACTS: tuple[ContactType, ...] = (
    NO_CONTACT,
    POINT_WITHOUT_FRICTION,
    LINE_WITHOUT_FRICTION,
    POINT_WITH_FRICTION,
    PLANAR_WITHOUT_FRICTION,
    SOFT_FINGER,
    LINE_WITH_FRICTION,
    PLANAR_WITH_FRICTION,
)


@dataclass(frozen=True, slots=True)
class Finger:
    """A finger: a serial chain of joints from the palm, touching the object through a contact.

    Attributes
    ----------
    joint_freedoms : tuple of int
        Freedoms of each finger joint, palm outward (revolute 1); one link
        per joint.
    contact : ContactType
        The contact with the object.

    Examples
    --------
    >>> Finger((1, 1, 1), POINT_WITH_FRICTION).freedoms
    6
    """

    joint_freedoms: tuple[int, ...]
    contact: ContactType

    def __post_init__(self) -> None:
        joints = tuple(self.joint_freedoms)
        for f in joints:
            if isinstance(f, bool) or not isinstance(f, int) or not 0 <= f <= 6:
                raise ValidationError(f"Expected joint freedoms as integers 0..6, got {f!r}")
        if not isinstance(self.contact, ContactType):
            raise ValidationError(
                f"Expected contact as a ContactType, got {type(self.contact).__name__}"
            )
        object.__setattr__(self, "joint_freedoms", joints)

    @property
    def freedoms(self) -> int:
        """Total freedoms along the chain, joints plus contact.

        Examples
        --------
        >>> Finger((1, 1), SOFT_FINGER).freedoms
        4
        """
        return sum(self.joint_freedoms) + self.contact.freedoms


@dataclass(frozen=True, slots=True)
class GraspMobility:
    """Salisbury's measures of a hand-object system.

    Attributes
    ----------
    mobility : int
        ``M``, mobility of the whole system, finger joints free (Grübler).
    mobility_locked : int
        ``M'``, mobility with the finger joints locked (negative: overconstrained).
    connectivity : int
        ``C``, connectivity of the object relative to the palm, joints free (0..m).
    connectivity_locked : int
        ``C'``, connectivity with the joints locked (0..m).

    Examples
    --------
    >>> grasp_mobility(figure_4_7_hand(SOFT_FINGER)).connectivity
    3
    """

    mobility: int
    mobility_locked: int
    connectivity: int
    connectivity_locked: int


def _connectivity(chain_freedoms: Sequence[int], m: int) -> int:
    # palm and object joined by one equivalent joint per finger of min(m, f_i) freedoms
    c = grubler(2, [min(m, f) for f in chain_freedoms], spatial=m == 6)
    return max(0, min(m, c))


def grasp_mobility(fingers: Sequence[Finger], *, spatial: bool = True) -> GraspMobility:
    """Return ``M``, ``M'``, ``C`` and ``C'`` of a hand grasping one object (section 4.3).

    The linkage has the palm (ground), one link per finger joint and the
    object: ``N = 2 + sum_i n_i`` links and ``g = sum_i (n_i + 1)`` joints
    (``n_i`` joints of finger ``i`` plus its contact). ``M`` is
    :func:`mechmanip.planar.grubler` of it; ``M'`` the same with every
    finger joint given zero freedoms (locked). ``C`` and ``C'`` are the
    connectivities described in the module docstring.

    Parameters
    ----------
    fingers : sequence of Finger
        At least one finger.
    spatial : bool
        Spatial (``m = 6``, default) or planar (``m = 3``) counting; planar
        contact freedoms are taken as given and must not exceed 3.

    Returns
    -------
    GraspMobility

    Raises
    ------
    ValidationError
        If there are no fingers or a freedom count exceeds ``m``.

    References
    ----------
    Mason 2001, section 4.3 (number synthesis of grasp, figure 4.7); exercises
    4.11-4.12; Salisbury 1982.

    Examples
    --------
    Exercise 4.11: the hand of figure 4.7 with frictionless point contacts
    still moves the object freely, but cannot immobilise it:

    >>> grasp_mobility(figure_4_7_hand(POINT_WITHOUT_FRICTION))
    GraspMobility(mobility=12, mobility_locked=3, connectivity=6, connectivity_locked=3)
    """
    fs = list(fingers)
    if not fs:
        raise ValidationError("Expected at least one finger, got none")
    for f in fs:
        if not isinstance(f, Finger):
            raise ValidationError(f"Expected fingers of type Finger, got {type(f).__name__}")
    m = 6 if spatial else 3
    n_links = 2 + sum(len(f.joint_freedoms) for f in fs)
    joints = [j for f in fs for j in f.joint_freedoms]
    contacts = [f.contact.freedoms for f in fs]
    if any(x > m for x in joints + contacts):
        raise ValidationError(
            f"Expected freedoms of at most {m} for a {'spatial' if spatial else 'planar'} hand"
        )
    mobility = grubler(n_links, joints + contacts, spatial=spatial)
    locked = grubler(n_links, [0] * len(joints) + contacts, spatial=spatial)
    c_free = _connectivity([f.freedoms for f in fs], m)
    c_locked = _connectivity(contacts, m)
    return GraspMobility(mobility, locked, c_free, c_locked)


def salisbury_satisfied(mobility: GraspMobility, *, spatial: bool = True) -> bool:
    """Salisbury's acceptance test: ``C = m`` (6 in space) and ``C' = 0``.

    Examples
    --------
    >>> salisbury_satisfied(grasp_mobility(figure_4_7_hand()))
    True
    >>> salisbury_satisfied(grasp_mobility(figure_4_7_hand(SOFT_FINGER)))
    False
    """
    m = 6 if spatial else 3
    return mobility.connectivity == m and mobility.connectivity_locked == 0


def figure_4_7_hand(contact: ContactType = POINT_WITH_FRICTION) -> tuple[Finger, ...]:
    """The grasp of figure 4.7: three fingers of three revolute joints each.

    Parameters
    ----------
    contact : ContactType
        The contact model (the book uses point contact with friction).

    Returns
    -------
    tuple of Finger

    Examples
    --------
    >>> len(figure_4_7_hand()), figure_4_7_hand()[0].joint_freedoms
    (3, (1, 1, 1))
    """
    return tuple(Finger((1, 1, 1), contact) for _ in range(3))
