"""The documented default tolerances of mechmanip, one per kind.

Every algorithm takes its tolerance as a keyword argument whose default is one
of these constants; no other bare thresholds appear inside algorithms (a test,
``tests/test_architecture.py``, rejects small float literals anywhere else).

Keywords: one spelling per kind
-------------------------------
==================  =========================================================
keyword             meaning
==================  =========================================================
``atol``            absolute tolerance, in the units of the quantity checked
``rtol``            relative tolerance, a fraction of the problem's own scale
                    (``|M|``, ``|q|``, a length scale, the largest singular
                    value); the default kind wherever a problem has a scale
``<what>_atol``,    a second tolerance of one routine, named for what it
``<what>_rtol``     bounds (``pivot_rtol``, ``unit_atol``, ``cone_atol``,
                    ``goal_atol``); never ``tol``, ``tolerance`` or ``eps``
``max_iterations``  an iteration, pivot or expansion cap
``edges``           pyramid edges of a linearised friction cone; default
                    :data:`PYRAMID_EDGES` everywhere (model, statics, simulator)
==================  =========================================================

Defaults
--------

``UNIT_ATOL``
    How far ``|n|`` may be from 1 for a vector accepted as a unit vector
    (normals, axes). Default ``1e-9``.
``GEOMETRY_ATOL``
    Absolute tolerance for geometric degeneracy: parallel lines, zero rotation
    angle, points at infinity, zero pitch denominators. Default ``1e-12``.
``RANK_RTOL``
    Relative singular-value threshold for numerical rank and null spaces.
    Default ``1e-10``.
``SYMMETRY_RTOL``
    Relative tolerance of input checks that a matrix is symmetric (inertia,
    QP matrices). Default ``1e-12``.
``PLUCKER_RTOL``
    Relative tolerance of the Plücker condition ``q . q0 = 0``. Default ``1e-9``.
``INTERIOR_POINT_ATOL``
    Accuracy, relative to the data scale, accepted from interior-point conic
    solvers (Clarabel) when their answers are re-checked: such solvers meet
    their stopping tolerances (about ``1e-10`` here) in scaled variables, so
    certificates are checked at ``1e-6``. Default ``1e-6``.

``PYRAMID_EDGES``
    Edges of a linearised friction cone (spatial contacts). Default ``8``.

Engine defaults follow below in sections, one per engine, each constant with
a ``#:`` comment saying what it bounds.

Examples
--------
>>> from mechmanip.tolerances import UNIT_ATOL
>>> UNIT_ATOL
1e-09
"""

from __future__ import annotations

UNIT_ATOL: float = 1e-9
GEOMETRY_ATOL: float = 1e-12
RANK_RTOL: float = 1e-10
INTERIOR_POINT_ATOL: float = 1e-6
SYMMETRY_RTOL: float = 1e-12
PLUCKER_RTOL: float = 1e-9
PYRAMID_EDGES: int = 8

# --- model (mechmanip) ---------------------------------------------------------
#: Cone computations of the graphical methods (Reuleaux, moment labeling, force
#: dual, oriented hulls), on unit homogeneous triples (mechmanip.graphical).
CONE_ATOL: float = 1e-9
#: Smallest ``|g_i x g_j|`` of two unit generators that defines a candidate facet.
CONE_PAIR_ATOL: float = 1e-6
#: Floor of the flatness ratio ``s_min / s_max`` below which a cone is computed in its plane.
CONE_FLAT_RTOL: float = 1e-13
#: Rounding noise zeroed in presented results (signed zeros, ``1e-17`` residues).
ROUNDOFF_ATOL: float = 1e-15
#: Polygon vertices of drawn regions closer than this to zero print as zero.
PRINT_SNAP_ATOL: float = 1e-13
#: How far ``R^T R`` may be from ``I`` (and ``det R`` from 1) for a rotation matrix.
ROTATION_ATOL: float = 1e-8
#: How far ``M + M^T`` may be from zero for a matrix accepted as skew-symmetric.
SKEW_ATOL: float = 1e-9
#: Distance tolerance of incidence tests: a point on a line, two lines that meet.
INCIDENCE_ATOL: float = 1e-9
#: Relative tolerance of reciprocal-product signs (reciprocal, repelling, contrary).
RECIPROCAL_RTOL: float = 1e-9
#: Presentation tolerance of the drawings (coincident points, empty arcs, clipped lines),
#: relative to the drawing's extent.
PLOT_RTOL: float = 1e-9

# --- symbolic engine -------------------------------------------------------------

# --- convex engine ---------------------------------------------------------------

# --- lcp engine ------------------------------------------------------------------
#: Contact modes (lcp.mode_*): relative tolerance of the mode decisions, i.e. the signs
#: of contact speeds, accelerations and slacks, and of parallel planes of the arrangement.
MODE_ATOL: float = 1e-9
#: Juggler (lcp.juggling): absolute tolerance (seconds) of the root search for the
#: time of the next impact (Brent's method).
JUGGLE_IMPACT_TIME_ATOL: float = 1e-14
#: Juggler: relative tolerance on the apex height of a converged juggle.
JUGGLE_APEX_RTOL: float = 1e-2
#: Juggler: absolute tolerance on the impact position of a converged juggle.
JUGGLE_X_ATOL: float = 1e-2
#: Tray tilting (lcp.tray): distance (m) and speed (m/s) within which a simulated
#: wrench counts as at rest in the corner.
TILT_CORNER_ATOL: float = 1e-3

# --- planning --------------------------------------------------------------------
#: Angles (radians) of parts orienting: breakpoints closer than this merge, one-sided
#: derivatives this small (times the part's size) vanish, periods match to this accuracy.
ORIENTING_ANGLE_ATOL: float = 1e-9
#: Slack (radians) by which each image of a Goldberg plan must be narrower than the next
#: interval; the plan tolerates orientation errors of half of it.
ORIENTING_PLAN_MARGIN: float = 1e-6
#: Angles within this of the period wrap to 0 (radians).
ORIENTING_WRAP_ATOL: float = 1e-12
#: Active vectors of neighbouring radius-function pieces this close are one piece.
ORIENTING_PIECE_ATOL: float = 1e-15
#: Vertex match tolerance of a rotational symmetry, relative to the polygon's size.
ORIENTING_SYMMETRY_ATOL: float = 1e-9
#: Inset (radians) from piece ends at which a plan's re-check samples the transfer function.
ORIENTING_CHECK_INSET: float = 1e-9
#: Lever (relative to the part's size) below which the orienting simulator's contact
#: normal passes through the centre of friction: the part does not turn.
ORIENTING_OFFSET_ATOL: float = 1e-12
#: Lever (relative to the part's size) at a contact switch below which the simulated
#: part rests there (semi-stable equilibrium).
ORIENTING_SWITCH_ATOL: float = 1e-9
#: Angle (radians) past a rest angle at which the orienting simulator probes the contact.
ORIENTING_PROBE_ANGLE: float = 1e-9
#: Default bound on node expansions of every planner search (BFP, NHP): ``max_iterations``.
PLANNING_MAX_ITERATIONS: int = 200_000

# --- application (command line, scenes, tour) ------------------------------------
#: Tour: quantities in closed form agree with the book to rounding.
TOUR_EXACT_ATOL: float = 1e-12
#: Tour: a quantity that must vanish exactly up to the last bits.
TOUR_ZERO_ATOL: float = 1e-15
#: Tour: results of geometric or iterative code agree with the book.
TOUR_ATOL: float = 1e-9
#: Tour: bisected (simulated) orientations agree with each other.
TOUR_SPREAD_ATOL: float = 1e-8
#: Tour: answers of an interior-point solver or a time-stepping simulation agree with the book.
TOUR_SOLVER_ATOL: float = 1e-6
#: Tour: the time step (s) of the bouncing-ball simulation (section 8.4).
TOUR_TIME_STEP: float = 1e-4
#: Tour: offset (radians) that moves sampled orientations off exact unstable ones.
TOUR_ANGLE_OFFSET: float = 1e-4

#: Every constant above (kept last, so that each section only adds its constants).
__all__ = sorted(name for name in dict(globals()) if name.isupper())
