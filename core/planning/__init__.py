"""mechmanip.planning: kinematic manipulation planning (Mason 2001, chapter 4).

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
``mechmanip.planning.plots``
    Drawings of all of the above.
"""
