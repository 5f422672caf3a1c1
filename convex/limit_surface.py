"""Planar sliding and limit surfaces (Mason 2001, section 6.6): the public names in one place.

The code lives in one module per topic; this module re-exports every public
name, so ``from mechmanip.convex.limit_surface import ...`` keeps working:

* :mod:`mechmanip.convex.support_distributions`: support distributions
  (points, the barbell, polygons by quadrature, rings) and the centre of
  friction;
* :mod:`mechmanip.convex.limit_surface_map`: the maximum-power map, twist to
  frictional load (eq. 6.24-6.25), and the dissipated power;
* :mod:`mechmanip.convex.limit_surface_inverse`: the inverse map, load to
  twists (the normal cone), and the gauge of the limit set (an SOCP);
* :mod:`mechmanip.convex.limit_surface_features`: facets, vertices, samples
  and plane sections;
* :mod:`mechmanip.convex.ellipsoid_limit_surface`: the ellipsoid
  approximation (exercise 6.6).

Examples
--------
>>> import numpy as np
>>> from mechmanip.convex.limit_surface import barbell, frictional_load
>>> bar = barbell()                       # 2 N over (0, -1), (0, 1), mu = 1 (figure 6.14)
>>> frictional_load(bar, [1.0, 0.0, 0.0]).load
array([2., 0., 0.])
>>> frictional_load(bar, [0.0, 0.0, 1.0]).load
array([0., 0., 2.])
"""

from __future__ import annotations

from mechmanip.convex.ellipsoid_limit_surface import EllipsoidLimitSurface, fit_ellipsoid
from mechmanip.convex.limit_surface_features import (
    LimitSurfaceFacet,
    LimitSurfaceVertex,
    limit_surface_facets,
    limit_surface_section,
    limit_surface_vertices,
    sample_limit_surface,
)
from mechmanip.convex.limit_surface_inverse import (
    NormalCone,
    limit_surface_gauge,
    twist_from_load,
)
from mechmanip.convex.limit_surface_map import (
    LoadSet,
    dissipated_power,
    friction_on_slider,
    frictional_load,
    load_jacobians,
)
from mechmanip.convex.support_distributions import (
    SupportDistribution,
    barbell,
    center_of_friction,
    point_supports,
    polygon_support,
    ring_support,
)

__all__ = [
    "EllipsoidLimitSurface",
    "LimitSurfaceFacet",
    "LimitSurfaceVertex",
    "LoadSet",
    "NormalCone",
    "SupportDistribution",
    "barbell",
    "center_of_friction",
    "dissipated_power",
    "fit_ellipsoid",
    "friction_on_slider",
    "frictional_load",
    "limit_surface_facets",
    "limit_surface_gauge",
    "limit_surface_section",
    "limit_surface_vertices",
    "load_jacobians",
    "point_supports",
    "polygon_support",
    "ring_support",
    "sample_limit_surface",
    "twist_from_load",
]
