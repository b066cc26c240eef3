"""A simple safe planner: each UAV flies toward its nearest known vehicle.

Goal of UAV i: the (estimated) position of the vehicle horizontally nearest to it;
with no vehicle known it holds its position.  Altitude rule: 1 m below Zmax.
Guidance and the safety filter that keeps (2)-(4) are in ``tracking``.
"""

from __future__ import annotations

import numpy as np

from ..base import Observation
from .guidance import TrackingPlanner


class NearestPlanner(TrackingPlanner):
    name = "nearest"

    def goals(self, observation: Observation):
        state = observation.uavs
        cars = observation.vehicle_positions()
        here = np.column_stack([state.x, state.y])
        if len(cars) == 0:
            return here, self.cruise_altitude(len(state.x))
        d = np.hypot(here[:, None, 0] - cars[None, :, 0], here[:, None, 1] - cars[None, :, 1])
        return cars[np.argmin(d, axis=1), :2], self.cruise_altitude(len(state.x))
