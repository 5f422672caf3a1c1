"""mechmanip.lcp: complementarity problems and multi-contact time stepping.

* :func:`solve_lcp`, :func:`all_lcp_solutions` and ``lemke.lemke``
  (:mod:`mechmanip.lcp.lemke`: the package attribute ``lemke`` stays the module);
* :class:`Simulator`, :class:`Body`, :class:`HalfSpace` (:mod:`mechmanip.lcp.dynamics`).

Examples
--------
>>> from mechmanip.lcp import solve_lcp
>>> solve_lcp([[2.0]], [-4.0]).z
array([2.])
"""

from __future__ import annotations

from mechmanip.lcp.dynamics import Body, HalfSpace, Simulator
from mechmanip.lcp.lemke import all_lcp_solutions, solve_lcp

__all__ = ["Body", "HalfSpace", "Simulator", "all_lcp_solutions", "solve_lcp"]
