"""mechmanip.convex: convex programs for closure, equilibrium, grasp quality and synthesis.

The main entry points, importable from here or from their modules:

* :func:`form_closure`, :func:`force_closure`, :func:`force_closure_batch`
  (:mod:`mechmanip.convex.closure`);
* :func:`equilibrium` (:mod:`mechmanip.convex.static_equilibrium`);
* the cone value :class:`PolyhedralCone` (:mod:`mechmanip.convex.polyhedral`),
  taken by :func:`cone_contains`, :func:`cone_is_full_space`
  (:mod:`mechmanip.convex.cones`), :func:`cone_faces`, :func:`cone_edges`,
  :func:`supplementary_cone` (:mod:`mechmanip.convex.cone_duality`) and
  :func:`twist_cone` (:mod:`mechmanip.convex.twist_cones`; all four also from
  :mod:`mechmanip.convex.duality`);
* :func:`ferrari_canny` (:mod:`mechmanip.convex.quality`);
* :func:`grasp_synthesis`, :func:`closure_exists_on_polygon`
  (:mod:`mechmanip.convex.synthesis`);
* the cvxpy models :func:`closure_problem`, :func:`equilibrium_problem`
  (:mod:`mechmanip.convex.modeling`);
* support distributions :func:`point_supports`, :func:`polygon_support`,
  :func:`ring_support`, :func:`center_of_friction`, the limit surface's
  :func:`frictional_load` and :func:`twist_from_load`, and :func:`fit_ellipsoid`
  (:mod:`mechmanip.convex.limit_surface`);
* pushing: :func:`voting_theorem`, :func:`stable_pushing_region`,
  :func:`minimum_power_motion`, :func:`simulate_pushing`
  (:mod:`mechmanip.convex.pushing`; plots in :mod:`mechmanip.convex.plots`);
* peg-in-hole wedging and jamming: :func:`peg_in_hole`, :func:`analyse_peg`
  (:mod:`mechmanip.convex.assembly`).

Every decision returns a result of the one protocol (:mod:`mechmanip.results`):
``status`` is a :class:`~mechmanip.results.Status` (``Status.CLOSURE is
Status.HOLDS``; the peg's ``WEDGED``, ``JAMMED`` and ``FREE`` are members
too), ``holds`` is the decision, ``stats`` the solver's report, and the proof
has its canonical name (``multipliers``, ``contact_forces``, ``escape_twist``,
``separating_vector``). The old status enums (``ClosureStatus``,
``EquilibriumStatus``, ``QualityStatus``, ``SynthesisStatus``,
``ExistenceStatus``, ``PegStatus``) are deprecated aliases of ``Status``.

Examples
--------
>>> from mechmanip.convex import form_closure
>>> from mechmanip.convex.examples import square_fingers
>>> form_closure(square_fingers()).holds
True
>>> from mechmanip.convex import equilibrium
>>> callable(equilibrium)
True
"""

from __future__ import annotations

from mechmanip._deprecation import install_moved_modules, module_getattr
from mechmanip.convex.assembly import analyse_peg, peg_in_hole
from mechmanip.convex.closure import force_closure, force_closure_batch, form_closure
from mechmanip.convex.cone_duality import cone_edges, cone_faces, supplementary_cone
from mechmanip.convex.cones import cone_contains, cone_is_full_space
from mechmanip.convex.limit_surface import (
    center_of_friction,
    fit_ellipsoid,
    frictional_load,
    point_supports,
    polygon_support,
    ring_support,
    twist_from_load,
)
from mechmanip.convex.modeling import closure_problem, equilibrium_problem
from mechmanip.convex.polyhedral import PolyhedralCone
from mechmanip.convex.pushing import (
    minimum_power_motion,
    simulate_pushing,
    stable_pushing_region,
    voting_theorem,
)
from mechmanip.convex.quality import ferrari_canny
from mechmanip.convex.static_equilibrium import equilibrium
from mechmanip.convex.synthesis import closure_exists_on_polygon, grasp_synthesis
from mechmanip.convex.twist_cones import twist_cone

__all__ = [
    "PolyhedralCone",
    "analyse_peg",
    "center_of_friction",
    "closure_exists_on_polygon",
    "closure_problem",
    "cone_contains",
    "cone_edges",
    "cone_faces",
    "cone_is_full_space",
    "equilibrium",
    "equilibrium_problem",
    "ferrari_canny",
    "fit_ellipsoid",
    "force_closure",
    "force_closure_batch",
    "form_closure",
    "frictional_load",
    "grasp_synthesis",
    "minimum_power_motion",
    "peg_in_hole",
    "point_supports",
    "polygon_support",
    "ring_support",
    "simulate_pushing",
    "stable_pushing_region",
    "supplementary_cone",
    "twist_cone",
    "twist_from_load",
    "voting_theorem",
]

# The module ``mechmanip.convex.equilibrium`` is now ``static_equilibrium``, so
# that the package attribute ``equilibrium`` is the function; the old module
# path stays for one release as a deprecated alias.
install_moved_modules("mechmanip.convex")

# Planning stable pushes moved to the planning layer (mechmanip.planning.push_planning).
__getattr__ = module_getattr(
    "mechmanip.convex",
    {
        "PegStatus": ("mechmanip.results", "Status"),
        "plan_stable_pushes": ("mechmanip.planning.push_planning", "plan_stable_pushes"),
        "stable_push_actions": ("mechmanip.planning.push_planning", "stable_push_actions"),
    },
)
