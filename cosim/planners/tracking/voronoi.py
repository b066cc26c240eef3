"""Benchmark 1: Voronoi-partition tracking (the paper's refs. [11], [13]).

Each known vehicle is assigned to its horizontally nearest UAV (the UAVs' Voronoi
cells); each UAV flies toward the centroid of its group, and holds its position
when its group is empty.  Altitude rule: 1 m below Zmax.  Same dynamics, limits
and safety filter as every planner (``tracking``): it never breaks (2)-(4).
"""

from __future__ import annotations

import numpy as np

from ..base import Observation
from .guidance import TrackingPlanner


class VoronoiPlanner(TrackingPlanner):
    name = "voronoi"

    def goals(self, observation: Observation):
        state = observation.uavs
        here = np.column_stack([state.x, state.y])
        goals = here.copy()
        cars = observation.vehicle_positions()
        if len(cars):
            d = np.hypot(here[:, None, 0] - cars[None, :, 0], here[:, None, 1] - cars[None, :, 1])
            owner = np.argmin(d, axis=0)  # ties: the lower UAV index
            for i in range(len(here)):
                mine = cars[owner == i]
                if len(mine):
                    goals[i] = mine[:, :2].mean(axis=0)
        return goals, self.cruise_altitude(len(here))
