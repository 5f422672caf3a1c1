"""mechmanip.planning: kinematic manipulation planning (Mason 2001, chapter 4)."""
