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
``<what>_rtol``     bounds (``pivot_atol``, ``unit_atol``, ``cone_atol``,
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
#: Fraction of the natural time scale |w0| / |dw/dt| during which the return-to-start
#: event of a torque-free motion is held off (its trivial zero at t = 0).
EVENT_HOLD_FRACTION: float = 1e-3
#: Relative tolerance of the symbolic engine's ODE integrations (scipy ``solve_ivp``,
#: DOP853): torque-free motion and polhodes (symbolic.euler), bracket manoeuvres
#: (symbolic.nonholonomic); conserved momentum and energy drift stay near it.
ODE_RTOL: float = 1e-11
#: Absolute tolerance of those integrations on unit-scale states (symbolic.euler).
ODE_ATOL: float = 1e-12
#: Absolute tolerance of the bracket-manoeuvre integration, whose net motion is
#: ``eps^2 [f, g]`` and must be resolved for small ``eps`` (symbolic.nonholonomic).
BRACKET_ODE_ATOL: float = 1e-13
#: Relative tolerance for recognising a floating-point principal moment as a rational
#: (``sympy.nsimplify``); the rational is kept only if it is an exact eigenvalue
#: (symbolic.inertia.principal_axes).
RATIONAL_RTOL: float = 1e-14
#: Smallest drawn extent of a plotted path, so that a path that does not move still
#: gets finite heading ticks (symbolic.plots).
PLOT_EXTENT_FLOOR: float = 1e-9

# --- convex engine ---------------------------------------------------------------
#: Clarabel's feasibility and gap tolerances (``solver_rtol``) in the limit-surface gauge
#: and the minimum-power SOCPs (sections 6.6 and 7.6).
FRICTION_SOCP_RTOL: float = 1e-10
#: Limit surface: two unit normal-cone rays closer than this are one (opposite: a half-plane).
LIMIT_SURFACE_RAY_ATOL: float = 1e-9
#: Limit surface: relative singular-value and sign tolerance of the normal cone's generators.
LIMIT_SURFACE_CONE_RTOL: float = 1e-7
#: Limit surface: coordinates of a plane section below this print as 0.
LIMIT_SURFACE_SNAP_ATOL: float = 1e-9
#: Limit surface: a support force within this fraction of ``mu N_i`` is saturated
#: (``saturation_rtol`` of ``twist_from_load``).
LIMIT_SURFACE_SATURATION_RTOL: float = 1e-5
#: Limit surface: a support speed (of a unit twist) at which Gauss-Newton polishing stops.
LIMIT_SURFACE_SPEED_ATOL: float = 1e-9
#: Limit surface: relative load residual that ends Gauss-Newton polishing.
LIMIT_SURFACE_POLISH_RTOL: float = 1e-15
#: Pushing: relative slack of strip and region membership (IC bounds, stable pushing
#: region, the no-roll witness).
PUSH_BOUND_RTOL: float = 1e-9
#: Pushing: slack (times an edge's length, at least 1) of a centre's membership in a piece
#: of the stable pushing region (``atol`` of ``StablePushingRegion.contains``).
PUSH_REGION_ATOL: float = 1e-9
#: Pushing: relative change of the pusher's friction bounds that ends the minimum-power
#: fixed point (``fixed_point_rtol``).
PUSH_FIXED_POINT_RTOL: float = 1e-9
#: Pushing: a secant step needs a residual change above this fraction of the force scale.
PUSH_SECANT_RTOL: float = 1e-14
#: Pushing: a pusher contact carrying less than this fraction of the friction scale is unloaded.
PUSH_LOADED_RTOL: float = 1e-7
#: Pushing: a contact sticks when its tangential force is below (1 - this) of the cone's edge.
PUSH_STICK_RTOL: float = 1e-6
#: Pushing: a slider twist below this fraction of the pusher speed is at rest (not polished).
PUSH_REST_RTOL: float = 1e-6
#: Pushing: residual norm at which Newton's polish of a motion has converged.
PUSH_POLISH_ATOL: float = 1e-14
#: Pushing re-check: supports slower than this fraction of ``|q|`` count as at rest (near a
#: facet, interior-point twists are accurate to about the square root of ``solver_rtol``).
PUSH_REST_SPEED_RTOL: float = 1e-4
#: Push simulation: segment parameters within this of [0, 1] are on the segment.
PUSH_SEGMENT_ATOL: float = 1e-9
#: Pushing: unit directions within this of parallel are parallel (contact normals in the
#: simulator, translations in the IC bounds).
PUSH_PARALLEL_ATOL: float = 1e-6
#: Push simulation: contact points closer than this are one.
PUSH_SAME_POINT_ATOL: float = 1e-7
#: Push simulation: gap below which a pusher contact is active (``contact_atol``).
PUSH_CONTACT_ATOL: float = 1e-6
#: Push simulation: a rotation (radians) per step below this integrates as a translation.
PUSH_ANGLE_ATOL: float = 1e-14
#: Statics (closure, equilibrium, cones, quality, synthesis): tolerance of the decisions
#: and certificate checks, relative to the scale of the data (the largest generator norm).
CERTIFICATE_ATOL: float = 1e-9
#: Statics, exact friction cones: the projection distance (relative to the normalised,
#: unit-scale wrenches) below which closure or equilibrium holds (``cone_atol``).
STATICS_CONE_ATOL: float = 1e-9
#: Statics: primal and dual feasibility tolerance handed to HiGHS (its smallest accepted
#: value; its default, 1e-7, is coarser than the certificate checks).
HIGHS_FEASIBILITY_ATOL: float = 1e-10
#: Cones: floor of the Gram-determinant fast path of the numerical rank, a bound on
#: ``(s_min / s_max)^2`` below which the rank is decided by an SVD instead.
GRAM_RANK_RTOL: float = 1e-12
#: Statics: the smallest data scale used to normalise a tolerance (avoids dividing by 0).
SCALE_FLOOR: float = 1e-300
#: Statics, cvxpy backend: certificate tolerance, relative to the data scale (conic
#: solvers behind cvxpy are accurate to about 1e-8).
CVXPY_ATOL: float = 1e-7
#: Statics, cvxpy backend: Clarabel is asked for ``CVXPY_ATOL`` times this, then times its
#: square when the answer does not re-check.
CVXPY_ACCURACY_STEP: float = 0.01
#: NNLS: relative tolerance of the KKT check of a non-negative least-squares solution.
NNLS_KKT_RTOL: float = 1e-9
#: NNLS: stopping tolerance of the bounded-variable least-squares fallback (BVLS).
BVLS_ATOL: float = 1e-14
#: Exact friction cones: Clarabel's feasibility and gap tolerances for the projection
#: onto a sum of second-order cones.
SOCP_ATOL: float = 1e-10
#: Synthesis: the smallest fraction of an edge by which a finger is moved off a vertex
#: before closure_exists_on_polygon gives up.
SYNTHESIS_MIN_INSET: float = 1e-6
#: Quality: Wolfe's nearest-point iteration stops when no generator lies beyond the current
#: point's supporting plane by more than this fraction of ``max|g| |y|`` (rounding of g . y).
QUALITY_NEAREST_RTOL: float = 1e-14

# --- lcp engine ------------------------------------------------------------------
#: LCPs (lcp.complementarity.all_lcp_solutions): tolerance of the basis enumeration,
#: relative to ``max(1, |M|, |q|)`` and to ``max(1, |z|)``.
LCP_ATOL: float = 1e-9
#: LCPs (lemke, solve_lcp): the scale-free re-check of a solution,
#: ``max_i |min(z_i / |z|, w_i / (|M| |z| + |q|)_i)|``, and of an infeasibility
#: certificate (``M' y <= rtol |M|' y``, ``q . y < -rtol |q| . y``).
LCP_RTOL: float = 1e-9
#: Lemke's method: entries of the equilibrated tableau (data scaled to magnitude ~1 by
#: powers of two) at or below this are not pivots, i.e. relative to the data's scale.
LEMKE_PIVOT_ATOL: float = 1e-12
#: Lemke's method: ratio-test values within this (times ``max(1, |ratio|)``, in the
#: equilibrated tableau) are ties, broken lexicographically.
LEMKE_TIE_ATOL: float = 1e-12
#: LCP as a QP (method="qp"): Clarabel's feasibility and gap tolerances (on the QP
#: normalised to ``max|M| = max|q| = 1``).
LCP_QP_SOLVER_ATOL: float = 1e-10
#: LCP by CasADi/IPOPT (method="casadi-nlp"): IPOPT's convergence tolerance.
LCP_NLP_SOLVER_ATOL: float = 1e-12
#: Time stepping (lcp.dynamics.Simulator): default activation distance (m); contacts with
#: a smaller gap (plus the distance covered in the step) enter the step.
STEP_ACTIVATION: float = 1e-3
#: Time stepping: default approach speed (m/s) above which Newton restitution applies.
STEP_IMPACT_SPEED: float = 1e-3
#: Time stepping, contact modes of a step: a contact with a normal impulse at or below
#: this (N s) and a separating normal speed is separating ("s").
STEP_IMPULSE_ATOL: float = 1e-12
#: Time stepping, contact modes: normal speed (m/s) above which a contact separates.
STEP_SEPARATION_ATOL: float = 1e-9
#: Time stepping, contact modes: tangential speed (m/s) at or below which a contact is
#: fixed ("f"), above it sliding ("l"/"r").
STEP_SLIP_ATOL: float = 1e-6
#: Time stepping (lcp.time_stepping): scale-free complementarity residual a step's LCP
#: answer must meet (each row block against its own ``|M| |z| + |q|``); a regularised
#: answer within its square root is kept and flagged inaccurate.
STEP_LCP_RTOL: float = 1e-9
#: Time stepping: the regularised fallback solves ``M + eps I`` with ``eps`` this
#: fraction of the equilibrated ``M``'s largest entry.
STEP_REGULARISATION_RTOL: float = 1e-10
#: Time stepping: block principal pivoting steps that polish Lemke's near-solution of a
#: step's LCP (each solves one basis exactly).
STEP_POLISH_MAX_ITERATIONS: int = 20
#: Time stepping, contacts between bodies (lcp.contact_detection): two candidate faces
#: whose separations differ by at most this fraction of the pair's size are a tie (the
#: previous step's face is kept); also the margin, as a fraction of a face's extent, by
#: which a point may lie beyond the face's edge and still be on it.
STEP_FACE_TIE_RTOL: float = 1e-9
#: Routh's method (lcp.impact_routh): relative accuracy of the certificate re-checks of
#: an impulse path (friction cone, consistent sliding modes, end of compression,
#: restitution, no energy gain under Poisson's law), scaled by the impulse and velocity.
IMPACT_CHECK_RTOL: float = 1e-9
#: Impulse-space diagrams (lcp.impact_plots): smallest normal-impulse extent drawn.
IMPULSE_PLOT_FLOOR: float = 1e-3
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
#: Push planning: inward offset of the chosen rotation centres, as a fraction of the
#: contact length (``margin`` of ``stable_push_actions``).
PUSH_ACTION_MARGIN: float = 1e-3
#: Push planning: a rotation (radians) over a step below this moves as a translation.
PUSH_PLAN_ANGLE_ATOL: float = 1e-15
#: Push planning certificate: relative accuracy of re-integrated poses and action centres.
PUSH_PLAN_CHECK_RTOL: float = 1e-9
#: Push planning certificate: relative slack of the goal check (the search's test is exact).
PUSH_PLAN_GOAL_RTOL: float = 1e-9
#: Push planning: default bound on NHP expansions (``max_iterations``; the plane is
#: unbounded without a workspace, so the bound ends a hopeless search with LIMIT).
PUSH_PLAN_MAX_ITERATIONS: int = 20_000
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
#: Scene files: the shortest time step ``simulation.h`` accepted (s).
SCENE_MIN_STEP: float = 1e-9
#: Scene files: the shortest normal or direction accepted (it is normalised).
SCENE_MIN_NORM: float = 1e-9
#: Scene files: asymmetry of a given 3 x 3 inertia, relative to its largest entry.
SCENE_SYMMETRY_RTOL: float = 1e-9
#: Scene files: smallest eigenvalue of a given 3 x 3 inertia, relative to its largest entry.
SCENE_DEFINITE_RTOL: float = 1e-12
#: Scene simulator: deepest initial penetration into fixed geometry, relative to body size.
SCENE_PENETRATION_RTOL: float = 1e-6
#: Command line: certificate entries below this fraction of the vector's largest entry print
#: as 0 (solver noise below the text's 6 significant digits; ``--json`` keeps the values).
CLI_DISPLAY_RTOL: float = 1e-6
#: Tour: quantities in closed form agree with the book to rounding.
TOUR_EXACT_ATOL: float = 1e-12
#: Tour: a quantity that must vanish exactly up to the last bits.
TOUR_ZERO_ATOL: float = 1e-15
#: Tour: results of geometric or iterative code agree with the book.
TOUR_ATOL: float = 1e-9
#: Tour: sampled extrema and bisected (simulated) orientations agree with the book.
TOUR_SPREAD_ATOL: float = 1e-8
#: Tour: answers of an interior-point solver or a time-stepping simulation agree with the book.
TOUR_SOLVER_ATOL: float = 1e-6
#: Tour: the time step (s) of the bouncing-ball simulation (section 8.4).
TOUR_TIME_STEP: float = 1e-4
#: Tour: offset (radians) that moves sampled orientations off exact unstable ones.
TOUR_ANGLE_OFFSET: float = 1e-4

#: Every constant above (kept last, so that each section only adds its constants).
__all__ = sorted(name for name in dict(globals()) if name.isupper())
