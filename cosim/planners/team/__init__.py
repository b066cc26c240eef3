"""Team planning beyond the paper: a slow layer assigning vehicles to UAVs (``assignment``),
the reference rule on it (``reference.AssignPlanner``, ``assign``) and the team planner
(``planner.TeamPlanner``, ``team``: the assignment over the MPC's bounded mode, measuring
the way around what the UAVs cannot overfly, ``detours``)."""

from .planner import TeamPlanner
from .reference import AssignPlanner

__all__ = ["AssignPlanner", "TeamPlanner"]
