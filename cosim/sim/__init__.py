"""The co-simulation: ``loop.run`` (planner periods with SUMO steps nested inside) and
what it hands observers (``records``)."""
