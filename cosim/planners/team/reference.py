"""The reference assignment rule (``assign``), a baseline for the team planner.

Each period the team layer (``assignment``) gives every UAV a distinct vehicle on the
cost  time to reach its position now at Delta1  - 0.3 x its age  - 5 s for keeping the
pairing, and the tracking guidance and safety filter fly each UAV toward its vehicle,
1 m below Zmax.  Its settings are fixed (``REFERENCE``), not read from ``[team]``, so the
baseline stays the same rule whatever the team planner is tuned to.
"""

from __future__ import annotations

import numpy as np

from ...model.terrain import Terrain
from ..base import Observation, PlanningProblem, PlanResult, TeamSettings
from ..tracking.guidance import TrackingPlanner
from .assignment import Assigner, mean_paths

#: The reference rule's settings.
REFERENCE = TeamSettings(age_weight=0.3, keep_bonus=5.0, every=1)


class AssignPlanner(TrackingPlanner):
    name = "assign"

    def __init__(self, problem: PlanningProblem, terrain: Terrain) -> None:
        super().__init__(problem, terrain)
        self.assigner = Assigner(REFERENCE, problem.cone_angle, problem.limits.v_max,
                                 problem.constraints.z_max - 1.0, predicted=False)
        self._pairing: tuple = ()

    def goals(self, observation: Observation):
        state = observation.uavs
        goals = np.column_stack([state.x, state.y])
        self._pairing = self.assigner.decide(observation)
        now = mean_paths(observation)[:, 0]
        ids = [p.id for p in observation.predictions]
        for i, vid in enumerate(self._pairing):
            if vid is not None:
                goals[i] = now[ids.index(vid), :2]
        return goals, self.cruise_altitude(len(state.x))

    def plan(self, observation: Observation) -> PlanResult:
        result = super().plan(observation)
        return PlanResult(result.sequence, result.predicted, counters=result.counters, stop=result.stop,
                          assignment=self._pairing)
