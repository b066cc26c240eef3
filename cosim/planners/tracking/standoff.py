"""Benchmark 2: standoff (formation) tracking of the targets' centroid (the paper's ref. [12]).

The team keeps a regular formation on a circle of radius ``STANDOFF_RADIUS`` [m]
around the centroid of all known vehicles, UAV i at angle 2 pi i / K, the whole
formation turning at ``ORBIT_RATE`` [rad/s] (the usual standoff orbit).  Each UAV
flies toward its formation slot; with no vehicle known it holds its position.
Altitude rule: 1 m below Zmax.  Same safety filter as every planner (``tracking``).
"""

from __future__ import annotations

import math

import numpy as np

from ..base import Observation
from .guidance import TrackingPlanner

#: Formation radius around the centroid [m], and the formation's turn rate [rad/s].
STANDOFF_RADIUS = 15.0
ORBIT_RATE = 0.1


class StandoffPlanner(TrackingPlanner):
    name = "standoff"

    def goals(self, observation: Observation):
        state = observation.uavs
        K = len(state.x)
        here = np.column_stack([state.x, state.y])
        cars = observation.vehicle_positions()
        if len(cars) == 0:
            return here, self.cruise_altitude(K)
        centre = cars[:, :2].mean(axis=0)
        radius = max(STANDOFF_RADIUS, self.problem.constraints.safe_distance / (2 * math.sin(math.pi / K))
                     if K > 1 else STANDOFF_RADIUS)
        angles = 2 * math.pi * np.arange(K) / K + ORBIT_RATE * observation.time
        goals = centre + radius * np.column_stack([np.cos(angles), np.sin(angles)])
        return goals, self.cruise_altitude(K)
