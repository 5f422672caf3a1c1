"""mechmanip.symbolic: SymPy derivations (Lie brackets, Euler's equations, impact laws)."""
