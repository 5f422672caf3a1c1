"""mechmanip.planning: manipulation planning (Mason 2001, chapter 4 and sections 7.4-7.5).

Modules (import them by full name; this package imports nothing itself):

``mechmanip.planning.cspace``
    C-space obstacles ``CO_A(B) = conv(vert(B) - vert(A))`` (eq. 4.4), convex
    decomposition and unions (exercise 4.3), theta slices (figure 4.4),
    occupancy grids with periodic axes and the two-link arm (figure 4.5).
``mechmanip.planning.visibility``
    Visibility-graph shortest paths (figure 4.1, figure 4.3).
``mechmanip.planning.search``
    BFP and NHP (sections 4.1-4.2) with unicycle and refrigerator-walk actions.
``mechmanip.planning.mobility``
    Salisbury's contact types and grasp mobility/connectivity (section 4.3).
``mechmanip.planning.orienting``
    Parts orienting (section 7.4): radius, push, diameter and squeeze
    functions, Goldberg's interval plans of square pushes and squeezes with
    symmetry, and an independent push/squeeze simulator.
``mechmanip.planning.assembly``
    And/or graphs of two-handed assembly sequences (figure 7.26). The
    peg-in-hole mechanics (wedging, jamming, RCC) are in
    ``mechmanip.convex.assembly``.
``mechmanip.planning.plots``
    Drawings of all of the above.
"""
