"""mechmanip.convex: convex programs for closure, equilibrium, grasp quality and pushing."""
