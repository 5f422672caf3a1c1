"""mechmanip.planning: manipulation planning (Mason 2001, chapter 4 and sections 7.4-7.5).

Modules (import them by full name; this package imports nothing itself):

``mechmanip.planning.cspace``
    C-space obstacles and grids (section 4.1), gathered from
    ``cobstacles`` (``CO_A(B) = conv(vert(B) - vert(A))``, eq. 4.4; convex
    decomposition and unions, exercise 4.3; round robots, figure 4.2),
    ``cspace_slices`` (theta slices, figure 4.4) and ``cspace_grids``
    (occupancy grids with periodic axes and the two-link arm, figure 4.5).
``mechmanip.planning.visibility``
    Visibility-graph shortest paths (figure 4.1, figure 4.3).
``mechmanip.planning.search``
    BFP and NHP (sections 4.1-4.2), gathered from ``bfp``, ``nhp`` and
    ``nhp_actions`` (unicycle and refrigerator-walk actions, collision checks).
``mechmanip.planning.mobility``
    Salisbury's contact types and grasp mobility/connectivity (section 4.3).
``mechmanip.planning.orienting``
    Parts orienting (section 7.4), gathered from ``radius_functions`` (radius
    and diameter functions), ``push_functions`` (push and squeeze functions
    with symmetry), ``goldberg`` (Goldberg's interval plans of square pushes
    and squeezes) and ``orienting_simulator`` (an independent push/squeeze
    simulator).
``mechmanip.planning.push_planning``
    Plans of stable pushes with NHP (section 7.3, figure 7.20).
``mechmanip.planning.assembly``
    And/or graphs of two-handed assembly sequences (figure 7.26). The
    peg-in-hole mechanics (wedging, jamming, RCC) are in
    ``mechmanip.convex.assembly``.
``mechmanip.planning.plots``
    Drawings of all of the above.
"""
