"""A custom planner in 30 lines: each UAV flies toward the known vehicle that has gone unseen
longest among those no other UAV is heading for, using cosim's tracking guidance and safety
filter (so (2)-(4) hold whatever the goals).

    cosim run --planner myplanner:LongestUnseen          # with this file in the working directory
"""

import numpy as np

from cosim.planners.tracking.guidance import TrackingPlanner


class LongestUnseen(TrackingPlanner):
    name = "longest-unseen"

    def goals(self, observation):
        state = observation.uavs
        here = np.column_stack([state.x, state.y])
        goals = here.copy()
        cars = observation.vehicle_positions()      # (L, 3) [m], estimated now
        if len(cars):
            ages = np.array([p.age for p in observation.predictions])  # [s] since last observed
            free = list(np.argsort(-ages, kind="stable"))
            for i in range(len(here)):               # UAVs in index order pick what is left
                if not free:
                    break
                d = np.hypot(*(cars[free, :2] - here[i]).T)
                pick = free.pop(int(np.argmin(d - 5.0 * ages[free])))
                goals[i] = cars[pick, :2]
        return goals, self.cruise_altitude(len(here))
