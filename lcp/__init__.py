"""mechmanip.lcp: complementarity problems, contact dynamics and impact."""
