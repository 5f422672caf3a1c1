"""mechmanip.convex: convex programs for closure, equilibrium, grasp quality and synthesis.

The main entry points, importable from here or from their modules:

* :func:`form_closure`, :func:`force_closure`, :func:`force_closure_batch`
  (:mod:`mechmanip.convex.closure`);
* ``equilibrium.equilibrium`` (the module :mod:`mechmanip.convex.equilibrium` keeps the
  package attribute ``equilibrium``, so import the function from the module);
* :func:`cone_contains`, :func:`cone_is_full_space` (:mod:`mechmanip.convex.cones`),
  :func:`cone_faces`, :func:`cone_edges`, :func:`supplementary_cone`,
  :func:`twist_cone` (:mod:`mechmanip.convex.duality`);
* :func:`ferrari_canny` (:mod:`mechmanip.convex.quality`);
* :func:`grasp_synthesis`, :func:`closure_exists_on_polygon`
  (:mod:`mechmanip.convex.synthesis`);
* the cvxpy models :func:`closure_problem`, :func:`equilibrium_problem`
  (:mod:`mechmanip.convex.modeling`).

Examples
--------
>>> from mechmanip.convex import form_closure
>>> from mechmanip.convex.examples import square_fingers
>>> form_closure(square_fingers()).holds
True
"""

from __future__ import annotations

from mechmanip.convex.closure import force_closure, force_closure_batch, form_closure
from mechmanip.convex.cones import cone_contains, cone_is_full_space
from mechmanip.convex.duality import cone_edges, cone_faces, supplementary_cone, twist_cone
from mechmanip.convex.modeling import closure_problem, equilibrium_problem
from mechmanip.convex.quality import ferrari_canny
from mechmanip.convex.synthesis import closure_exists_on_polygon, grasp_synthesis

__all__ = [
    "closure_exists_on_polygon",
    "closure_problem",
    "cone_contains",
    "cone_edges",
    "cone_faces",
    "cone_is_full_space",
    "equilibrium_problem",
    "ferrari_canny",
    "force_closure",
    "force_closure_batch",
    "form_closure",
    "grasp_synthesis",
    "supplementary_cone",
    "twist_cone",
]
