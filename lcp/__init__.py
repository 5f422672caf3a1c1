"""mechmanip.lcp: complementarity problems, multi-contact time stepping and contact modes.

* :func:`lemke`, :func:`solve_lcp`, :func:`all_lcp_solutions`
  (:mod:`mechmanip.lcp.complementarity`);
* :class:`Simulator` of :class:`mechmanip.RigidBody` values against :class:`HalfSpace`
  geometry (:mod:`mechmanip.lcp.dynamics`; ``Body`` is a deprecated callable);
* contact modes (:mod:`mechmanip.lcp.modes`, for a planar
  :class:`mechmanip.RigidBody` with contacts): :func:`contact_mode_arrangement`,
  :func:`solve_mode`, :func:`mode_dynamics`, :func:`mode_wrench_cone`;
* tray tilting (:mod:`mechmanip.lcp.tray`): :func:`allen_wrench`,
  :func:`tilt_mode_map`, :func:`tilt_plan`, :func:`simulate_tilt`;
* impact by Routh's method (:mod:`mechmanip.lcp.routh`): :func:`routh_impact`,
  :func:`body_impact`, :func:`particle_impact`, :class:`RouthImpact`,
  :class:`BodyImpact` (results in :mod:`mechmanip.lcp.impact_results`); plots in
  :mod:`mechmanip.lcp.impact_plots`;
* the mirror-law juggler (:mod:`mechmanip.lcp.juggling`): :func:`juggle`,
  :class:`MirrorLaw`, :class:`Puck`.

Examples
--------
>>> from mechmanip.lcp import solve_lcp
>>> solve_lcp([[2.0]], [-4.0]).z
array([2.])
"""

from __future__ import annotations

from mechmanip._deprecation import install_moved_modules, module_getattr
from mechmanip.lcp.complementarity import all_lcp_solutions, lemke, solve_lcp
from mechmanip.lcp.dynamics import Body, HalfSpace, Simulator
from mechmanip.lcp.juggling import MirrorLaw, Puck, juggle
from mechmanip.lcp.modes import (
    PlanarBody,
    contact_mode_arrangement,
    mode_dynamics,
    mode_of_twist,
    mode_wrench_cone,
    solve_mode,
)
from mechmanip.lcp.routh import (
    BodyImpact,
    RouthImpact,
    body_impact,
    particle_impact,
    routh_impact,
)
from mechmanip.lcp.tray import allen_wrench, simulate_tilt, tilt_mode_map, tilt_plan

__all__ = [
    "Body",
    "BodyImpact",
    "HalfSpace",
    "MirrorLaw",
    "PlanarBody",
    "Puck",
    "RouthImpact",
    "Simulator",
    "all_lcp_solutions",
    "allen_wrench",
    "body_impact",
    "contact_mode_arrangement",
    "juggle",
    "lemke",
    "mode_dynamics",
    "mode_of_twist",
    "mode_wrench_cone",
    "particle_impact",
    "routh_impact",
    "simulate_tilt",
    "solve_lcp",
    "solve_mode",
    "tilt_mode_map",
    "tilt_plan",
]

# The module ``mechmanip.lcp.lemke`` is now ``complementarity``, so that the
# package attribute ``lemke`` is the function; the old module path stays for
# one release as a deprecated alias.
install_moved_modules("mechmanip.lcp")

# Deprecated status enums (one release): DynamicsStatus and ImpactStatus are Status.
__getattr__ = module_getattr(
    "mechmanip.lcp",
    {
        "DynamicsStatus": ("mechmanip.results", "Status"),
        "ImpactStatus": ("mechmanip.results", "Status"),
    },
)
