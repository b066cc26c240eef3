"""How long each known vehicle has gone unseen, as the planners judge it (``AgeTracker``).

A vehicle's age [s] at a plan time is the time since some UAV last saw it: cone (5) at the
UAVs' positions then and, given the terrain, the terrain's line of sight (without it, the
cone only: the planners that model no line of sight, and the reference rule ``assign``,
whose age is the time since the vehicle was under some footprint), judged at the plan
times from the vehicles' estimated positions; before that, since the planner first knew it.
Where the terrain hides vehicles (the city, the canyon) the cone alone counted a vehicle
behind a building below a UAV as just seen, and no one went to look.  In the
observed-information mode a vehicle lost from view thus grows older.  Read by the team
layer's assignment (``team.assignment``) and by the age-of-information term of the MPC's
bounded mode (``objective.age``, ``model.objective``).
"""

from __future__ import annotations

import numpy as np

from ..model.terrain import Terrain
from ..model.visibility import in_cone, sight
from .base import Observation


class AgeTracker:
    """When each vehicle was last seen, over a run (module docstring)."""

    def __init__(self, cone_angle: float, terrain: Terrain | None = None) -> None:
        """``cone_angle`` alpha [rad]; ``terrain``: judge the line of sight on it too (None:
        the cone only)."""
        self.cone_angle, self.terrain = cone_angle, terrain
        self.last_seen: dict[str, float] = {}

    def update(self, observation: Observation, now: np.ndarray) -> np.ndarray:
        """(L,) [s]: each known vehicle's age, after updating who is seen now (``now`` (L, 3)
        [m], the vehicles' estimated positions)."""
        s, t = observation.uavs, observation.time
        uavs = np.column_stack([s.x, s.y, s.z])
        if self.terrain is not None and len(now):
            under = sight(uavs, now, self.terrain, self.cone_angle).seen.any(axis=0)
        else:
            under = in_cone(uavs, now, self.cone_angle).any(axis=0)
        out = np.zeros(len(now))
        for j, p in enumerate(observation.predictions):
            if under[j] or p.id not in self.last_seen:
                self.last_seen[p.id] = t
            out[j] = t - self.last_seen[p.id]
        return out
