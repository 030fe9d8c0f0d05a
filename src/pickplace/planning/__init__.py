"""Motion planning: OMPL setup, collision and motion validation, PRM roadmaps, pick-and-place tasks."""
